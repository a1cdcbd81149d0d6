// hyperdog_render_stand: renders the model standing on the ground to a PNG (the README
// picture, docs/images/stand.png).
//   hyperdog_render_stand [--model URDF] [--out PNG] [--width W] [--height H]
//                         [--camera follow|fixed|side|top] [--no-hud] [--trot T_S]

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "render/image_io.hpp"
#include "render/renderer.hpp"
#include "sim/app/robot_scene.hpp"
#include "sim/app/tools/stand_pose.hpp"
#include "sim/model/urdf_model.hpp"

int main(int argc, char** argv) {
  using namespace hyperdog;
  // Arguments.
  std::string model_path = HYPERDOG_DEFAULT_MODEL, out = "stand.png";
  render::RenderOptions options;
  options.width = 480;
  options.height = 360;
  double trot_t_s = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--model")
      model_path = value();
    else if (a == "--out")
      out = value();
    else if (a == "--width")
      options.width = std::atoi(value().c_str());
    else if (a == "--height")
      options.height = std::atoi(value().c_str());
    else if (a == "--camera")
      options.camera = value();
    else if (a == "--no-hud")
      options.hud = false;
    else if (a == "--trot")
      trot_t_s = std::atof(value().c_str());
    else {
      std::fprintf(
          stderr,
          "usage: %s [--model URDF] [--out PNG] [--width W] [--height H] [--camera MODE] [--no-hud] [--trot T_S]\n",
          argv[0]);
      return 2;
    }
  }
  // Model, scene, one frame.
  try {
    const sim::ModelSpec model = sim::load_urdf(model_path);
    render::validate(options);  // bad options before the mesh files are read
    const render::SceneStatic scene{sim::robot_scene(model), {render::make_ground()}};
    render::Renderer renderer(scene, options);
    const render::FrameState frame =
        trot_t_s >= 0 ? sim::tools::trot_frame(model, trot_t_s) : sim::tools::stand_frame(model);
    render::write_png(out, renderer.render(frame));
    std::printf("wrote %s (%dx%d, camera %s)\n", out.c_str(), options.width, options.height, options.camera.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
