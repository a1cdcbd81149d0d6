#include "render/renderer.hpp"
#include "hyperdog/firmware/firmware.hpp"
