#include "sim/physics/world.hpp"
