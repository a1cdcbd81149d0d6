#include "sim/run/output_file.hpp"
