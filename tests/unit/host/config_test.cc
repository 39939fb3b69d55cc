// The TOML configuration: defaults, files, --set, and their bad forms.
#include "host/config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace tactus::host {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

// fuzz_config's first finding: a string read from escapes ("\r", a backslash, a quote)
// dumped raw and did not read back.
TEST(Config, StringsWithEscapesDumpToTomlThatReadsBack) {
  HostConfig c;
  ASSERT_EQ(ParseConfigText("[explore]\nout = \"a\\\\b\\r\\\"c\\u0001\"\n", "in.toml", c), "");
  EXPECT_EQ(c.explore.out, std::string("a\\b\r\"c\x01"));
  const std::string dump = DumpConfig(c);
  HostConfig back;
  ASSERT_EQ(ParseConfigText(dump, "dump.toml", back), "");
  EXPECT_EQ(back.explore.out, c.explore.out);
  EXPECT_EQ(DumpConfig(back), dump);
}

TEST(Config, TheDumpReadsBackToTheSameConfiguration) {
  HostConfig changed;
  ASSERT_EQ(SetConfigKey("explore.object=cone", changed), "");
  ASSERT_EQ(SetConfigKey("explore.at_mm=[400, -20.5]", changed), "");
  ASSERT_EQ(SetConfigKey("calibration.valid=true", changed), "");
  ASSERT_EQ(SetConfigKey("verify.frictions=[0.1]", changed), "");
  const std::string path = Write("tactus_config_roundtrip.toml", DumpConfig(changed));
  HostConfig read;
  ASSERT_EQ(LoadConfigFile(path, read), "");
  EXPECT_EQ(DumpConfig(read), DumpConfig(changed));
  EXPECT_EQ(read.explore.object, "cone");
  EXPECT_EQ(read.explore.at_mm, (std::vector<double>{400.0, -20.5}));
  EXPECT_TRUE(read.calibration.valid);
  EXPECT_EQ(read.verify.frictions, std::vector<double>{0.1});
}

TEST(Config, AFileChangesOnlyWhatItNames) {
  HostConfig c;
  ASSERT_EQ(LoadConfigFile(Write("tactus_config_part.toml", "[model]\nsegments = 64\n"), c), "");
  EXPECT_EQ(c.model.segments, 64u);
  EXPECT_EQ(c.model.subdivisions, HostConfig{}.model.subdivisions);
  EXPECT_EQ(c.explore.object, "bottle");
}

TEST(Config, BadFilesNameTheLineAndLeaveTheConfigurationAlone) {
  HostConfig c;
  const std::string unknown =
      Write("tactus_config_unknown.toml", "[model]\nsegments = 64\nsegmnts = 3\n");
  EXPECT_EQ(LoadConfigFile(unknown, c),
            unknown + ":3: unknown key 'model.segmnts' (tactus config --dump lists them)");
  EXPECT_EQ(c.model.segments, 128u);  // not even the good line before it
  const std::string range = Write("tactus_config_range.toml", "[explore]\nplanes = 200\n");
  EXPECT_EQ(LoadConfigFile(range, c), range + ":2: 'explore.planes' wants an integer from 0 to 96");
  const std::string type = Write("tactus_config_type.toml", "[verify]\ndrift = \"yes\"\n");
  EXPECT_EQ(LoadConfigFile(type, c), type + ":2: 'verify.drift' wants true or false");
  const std::string syntax = Write("tactus_config_syntax.toml", "[explore\n");
  EXPECT_EQ(LoadConfigFile(syntax, c).rfind(syntax + ":1: ", 0), 0u);
  EXPECT_EQ(LoadConfigFile("no-such.toml", c), "cannot open 'no-such.toml'");
  EXPECT_EQ(DumpConfig(c), DumpConfig(HostConfig{}));
}

TEST(Config, SetTakesTomlValuesAndBareStrings) {
  HostConfig c;
  EXPECT_EQ(SetConfigKey("explore.object=rounded_box", c), "");
  EXPECT_EQ(c.explore.object, "rounded_box");
  EXPECT_EQ(SetConfigKey("rig.stiffness_n_per_m=5000", c), "");  // an integer for a number
  EXPECT_EQ(c.rig.stiffness_n_per_m, 5000.0);
  EXPECT_EQ(SetConfigKey("explore.at_mm=[1]", c),
            "--set: 'explore.at_mm' wants 2 numbers from -2000.0 to 2000.0 in [ ]");
  EXPECT_EQ(SetConfigKey("nothing", c), "--set wants section.key=VALUE, not 'nothing'");
  EXPECT_EQ(SetConfigKey("rig.static_friction=0.1", c),
            "--set: rig.static_friction must be at least rig.kinetic_friction");
  EXPECT_EQ(c.rig.static_friction, 0.35);
}

TEST(Config, GlobalOptionsAreTakenOutOfTheArguments) {
  HostConfig c;
  std::string a0 = "tactus", a1 = "explore", a2 = "--set", a3 = "explore.seed=7", a4 = "--quiet";
  char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), a4.data(), nullptr};
  int argc = 5;
  ASSERT_EQ(ApplyGlobalOptions(argc, argv, c), "");
  EXPECT_EQ(argc, 3);
  EXPECT_EQ(std::string(argv[1]), "explore");
  EXPECT_EQ(std::string(argv[2]), "--quiet");
  EXPECT_EQ(c.explore.seed, 7u);
}

}  // namespace
}  // namespace tactus::host
