// hyperdog render-check: a model's visuals against its collision geometry, rendered.

#include <cstdio>
#include <filesystem>

#include "render/options.hpp"
#include "sim/app/commands.hpp"
#include "sim/app/render_check.hpp"
#include "sim/model/model_error.hpp"

namespace hyperdog::sim {

int render_check_command(const RenderCheckArgs& args) {
  RenderCheckOptions o;
  o.min_iou = args.min_iou;
  o.min_shadow_iou = args.min_shadow_iou;
  o.mesh_frame = args.raw_mesh_vertices ? MeshFrame::kRawVertices : MeshFrame::kSceneGraph;
  o.out_dir = args.out_dir;
  try {
    const ModelSpec model = load_urdf(args.urdf);
    std::printf("render check of %s (%s): visual against collision silhouettes, joints at 0%s\n", model.name.c_str(),
                model.path.c_str(), args.raw_mesh_vertices ? ", meshes as raw vertices" : "");
    const RenderCheck check = check_render(model, o);
    std::fputs(format_render_check(check, o).c_str(), stdout);
    return check.pass ? kExitOk : kExitFailed;
  } catch (const ModelError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  } catch (const render::RenderError& e) {
    std::fprintf(stderr, "error: %s: %s\n", args.urdf.c_str(), e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    std::fprintf(stderr, "error: --out %s: %s\n", args.out_dir.c_str(), e.what());
  }
  return kExitBadInput;
}

}  // namespace hyperdog::sim
