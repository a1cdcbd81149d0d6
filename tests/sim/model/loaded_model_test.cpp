// The model file read once: ModelSpec and the <twin> element from the same text, the twin
// empty only when the file has none, and every read or parse problem a ModelError naming the file.

#include "sim/model/loaded_model.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/model/model_error.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

constexpr char kPlainRobot[] = R"(<robot name="plain">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
</robot>
)";

std::string error_of(const std::string& xml, const std::string& path) {
  try {
    parse_model(xml, path);
  } catch (const ModelError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ModelError for " << path;
  return "";
}

TEST(LoadedModel, TheHyperdogFileGivesBothPartsFromOneRead) {
  const LoadedModel m = load_model(HYPERDOG_MODEL);
  EXPECT_EQ(m.spec.name, "hyperdog");
  ASSERT_TRUE(m.twin.has_value());
  EXPECT_EQ(m.twin->servos.size(), 12u);
  EXPECT_EQ(m.twin->file, HYPERDOG_MODEL);
  // Both parts agree with the parsers called on their own.
  const ModelSpec alone = load_urdf(HYPERDOG_MODEL);
  EXPECT_EQ(m.spec.links.size(), alone.links.size());
  EXPECT_EQ(m.spec.joints.size(), alone.joints.size());
  EXPECT_EQ(m.twin->legs.size(), parse_twin_spec_file(HYPERDOG_MODEL).legs.size());
}

TEST(LoadedModel, AFileWithoutTwinElementHasNoTwin) {
  const LoadedModel m = parse_model(kPlainRobot, "plain.urdf");
  EXPECT_EQ(m.spec.name, "plain");
  EXPECT_FALSE(m.twin.has_value());
}

TEST(LoadedModel, AnUnreadableFileIsAnErrorNotAModelWithoutTwin) {
  try {
    load_model("/nonexistent/robot.urdf");
    ADD_FAILURE() << "no ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf: cannot open the model file"), std::string::npos)
        << e.what();
  }
  // A folder opens but cannot be read as a file.
  const fs::path dir = fs::temp_directory_path() / ("hyperdog_loaded_model_dir_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  EXPECT_THROW(load_model(dir.string()), ModelError);
  fs::remove_all(dir);
}

TEST(LoadedModel, AMalformedTwinElementIsAnErrorWithFileAndLine) {
  std::ifstream in(HYPERDOG_MODEL);
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = xml.find("\n  <twin");
  ASSERT_NE(at, std::string::npos);
  xml.insert(xml.find('>', at) + 1, "\n<bogus/>");
  // Named beside the real file, so its relative mesh paths resolve.
  const std::string path = (fs::path(HYPERDOG_MODEL).parent_path() / "bad_twin.urdf").string();
  const std::string msg = error_of(xml, path);
  EXPECT_NE(msg.find(path + ":"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown element in <twin>"), std::string::npos) << msg;
}

TEST(LoadedModel, MalformedXmlIsAnErrorWithFileAndLine) {
  const std::string msg = error_of("<robot name=\"x\">\n<link name=\"a\">\n</robot>\n", "broken.urdf");
  EXPECT_NE(msg.find("broken.urdf:"), std::string::npos) << msg;
}

}  // namespace
}  // namespace hyperdog::sim
