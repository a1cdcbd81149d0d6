// The model file read once into its URDF and <twin> parts.

#include "sim/model/loaded_model.hpp"

#include <fstream>
#include <sstream>

#include "sim/model/model_error.hpp"

namespace hyperdog::sim {

LoadedModel load_model(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path + ": cannot open the model file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ModelError(path + ": cannot read the model file");
  return parse_model(text.str(), path);
}

LoadedModel parse_model(const std::string& xml, const std::string& path) {
  LoadedModel m;
  m.spec = parse_urdf(xml, path);
  m.twin = parse_twin_spec_if_present(xml, path);
  return m;
}

}  // namespace hyperdog::sim
