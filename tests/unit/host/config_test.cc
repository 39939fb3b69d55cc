// The TOML configuration: defaults, files, --set, and their bad forms.
#include "host/config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "firmware/linux/config_file.h"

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
  EXPECT_TRUE(read.settings.calibration.valid);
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

// One configuration for tactus and tactus-fw: the host's keys in the sections tactus-fw
// passes over, the run's parameters in none of them.
TEST(Config, HostKeysAreInTheHostSectionsAndTheRunsKeysInNone) {
  const std::vector<std::string>& host = config::HostSections();
  const auto in_host = [&host](const std::string& name) {
    for (const std::string& s : host) {
      if (name.rfind(s + ".", 0) == 0) return true;
    }
    return false;
  };
  std::size_t run_keys = 0;
  for (const std::string& name : ConfigKeyNames()) {
    if (config::FindParameter(name.c_str()) != nullptr) {
      EXPECT_FALSE(in_host(name)) << name;
      ++run_keys;
    } else {
      EXPECT_TRUE(in_host(name)) << name;
    }
  }
  EXPECT_EQ(run_keys, config::ParameterCount());
}

TEST(Config, TheRunsParametersReadInTheirUnitsAndAreRefusedOutOfRange) {
  HostConfig c;
  ASSERT_EQ(
      ParseConfigText("[tool]\ntip_radius_mm = 8\ntip_centre_mm = [0, 0, 120]\n"
                      "[arm]\nupper_deg = [200, 100, 150, 180, 110, 300]\nmodel = \"rv4fr\"\n",
                      "lab.toml", c),
      "");
  EXPECT_NEAR(c.settings.robot.tool.tip_radius, 0.008, 1e-15);
  EXPECT_NEAR(c.settings.robot.tool.tip_centre.z(), 0.120, 1e-15);
  // The model comes first whatever the file's order: the limits after it stand.
  EXPECT_EQ(std::string(c.settings.robot.arm.name), "RV-4FR");
  EXPECT_NEAR(c.settings.robot.arm.joints[1].upper, 100.0 * 3.14159265358979323846 / 180.0, 1e-15);
  EXPECT_EQ(SetConfigKey("limits.force_limit_n=50", c),
            "--set: 'limits.force_limit_n' wants a number from 0.5 to 40.0 (N)");
  EXPECT_EQ(SetConfigKey("arm.model=rv9", c), "--set: 'arm.model' wants one of rv2fr rv4fr rv7fl");
  EXPECT_EQ(SetConfigKey("explorer.max_escapes=2.5", c),
            "--set: 'explorer.max_escapes' wants an integer from 0.0 to 100.0");
  const std::string thick = Write("tactus_config_thick.toml", "[tool]\nshaft_radius_mm = 9\n");
  EXPECT_EQ(LoadConfigFile(thick, c).rfind(thick + ": the run's parameters do not make", 0), 0u);
  EXPECT_NEAR(c.settings.robot.tool.shaft_radius, 0.004, 1e-15);  // unchanged
  // The message names the part that fails.
  const std::string swapped = Write("tactus_config_swapped.toml",
                                    "[contact]\non_threshold_n = 0.1\noff_threshold_n = 0.2\n");
  EXPECT_EQ(LoadConfigFile(swapped, c),
            swapped +
                ": the run's parameters do not make a valid configuration: the contact "
                "detector (contact.off_threshold_n must be below contact.on_threshold_n)");
  EXPECT_EQ(c.settings.controller.detector.on_threshold_n, 0.15);  // unchanged
}

TEST(Config, TheChangedKeysDumpReadsBackToTheSameConfiguration) {
  HostConfig c;
  ASSERT_EQ(SetConfigKey("tool.tip_radius_mm=7.5", c), "");
  ASSERT_EQ(SetConfigKey("rig.kinetic_friction=0.2", c), "");
  const std::string changed = DumpConfig(c, true);
  EXPECT_NE(changed.find("tip_radius_mm = 7.5"), std::string::npos);
  EXPECT_NE(changed.find("kinetic_friction = 0.2"), std::string::npos);
  EXPECT_EQ(changed.find("segments"), std::string::npos);  // at its default
  HostConfig back;
  ASSERT_EQ(ParseConfigText(changed, "changed.toml", back), "");
  EXPECT_EQ(DumpConfig(back), DumpConfig(c));
}

// tactus-fw's reading of the same file: the host's sections passed over, a mistyped key of
// its own refused with its line.
TEST(Config, TactusFwReadsTheSameFileAndPassesOverTheHostsKeys) {
  HostConfig host;
  ASSERT_EQ(SetConfigKey("tool.tip_radius_mm=8", host), "");
  ASSERT_EQ(SetConfigKey("explore.object=cone", host), "");
  const std::string path = Write("tactus_config_fw.toml", DumpConfig(host));
  config::Settings fw;
  ASSERT_EQ(config::LoadSettingsFile(path, fw), "");
  EXPECT_NEAR(fw.robot.tool.tip_radius, 0.008, 1e-15);
  const std::string typo = Write("tactus_config_fw_typo.toml",
                                 "[explore]\nobjct = 1\n[tool]\n"
                                 "tip_radius = 8\n");
  EXPECT_EQ(config::LoadSettingsFile(typo, fw),
            typo + ":4: unknown key 'tool.tip_radius' (tactus config --dump lists them)");
  EXPECT_EQ(config::SetSetting("devices.ati_base=300", fw),
            "--set: 'devices.ati_base' wants an integer from 0.0 to 127.0");
  EXPECT_EQ(config::SetSetting("devices.can=can1", fw), "");
  EXPECT_EQ(std::string(fw.devices.can), "can1");
  EXPECT_NE(config::DumpSettings(fw).find("can = \"can1\""), std::string::npos);
  // The operator's mission: one set of keys, the core's, for tactus teleop and tactus-fw.
  ASSERT_EQ(SetConfigKey("teleop_skill.max_speed_mm_s=20", host), "");
  ASSERT_EQ(SetConfigKey("teleop_skill.stale_ms=80", host), "");
  const std::string teleop = Write("tactus_config_fw_teleop.toml", DumpConfig(host, true));
  ASSERT_EQ(config::LoadSettingsFile(teleop, fw), "");
  EXPECT_NEAR(fw.controller.teleop.max_speed, 0.020, 1e-15);
  EXPECT_NEAR(fw.controller.teleop.stale_s, 0.080, 1e-15);
  EXPECT_NEAR(host.settings.controller.teleop.max_speed, 0.020, 1e-15);
}

}  // namespace
}  // namespace tactus::host
