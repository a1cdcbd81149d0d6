#include "sim/run/runner.hpp"
