// Breaks the mujoco/ rule: the MJCF writer may not know the Bullet world.
#include "sim/physics/world.hpp"
