#include "sim/model/mesh.hpp"
