#include "hyperdog/firmware/firmware.hpp"
#include "render/renderer.hpp"
