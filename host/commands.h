// The `tactus` subcommands (host/main.cc dispatches to them).
#pragma once

#include "host/config.h"

namespace tactus::host {

// tactus explore [--object NAME|FILE] [--out DIR] [--seed N] [--at X,Y] [--max-time S] [--quiet]
int ExploreCommand(int argc, char** argv, const HostConfig& config);
extern const char* const kExploreHelp;

// tactus object NAME|PROFILE.csv --stl FILE [--segments N]: the rig's object as a closed STL
int ObjectCommand(int argc, char** argv);
extern const char* const kObjectHelp;

// tactus replay RUN_DIR [--out DIR] ...: the model, its files and metrics from a saved run
int ReplayCommand(int argc, char** argv, const HostConfig& config);
extern const char* const kReplayHelp;

// tactus verify [--friction MU,...] ...: the paper's verification on the simulated rig
int VerifyCommand(int argc, char** argv, const HostConfig& config);
extern const char* const kVerifyHelp;

// tactus report RUN_DIR [--out DIR]: report.html and the SVG plots from a run folder
int ReportCommand(int argc, char** argv);
extern const char* const kReportHelp;

// tactus calibrate [--poses N] [--save FILE]: bias and tool gravity, saved to the configuration
int CalibrateCommand(int argc, char** argv, const HostConfig& config);
extern const char* const kCalibrateHelp;

// tactus teleop [--stylus FILE] [--out DIR]: the manual exploration with the Omni
int TeleopCommand(int argc, char** argv, const HostConfig& config);
extern const char* const kTeleopHelp;

// tactus export RUN_DIR --format stl|obj|ply|glb [--out FILE]: the model in one format
int ExportCommand(int argc, char** argv);
extern const char* const kExportHelp;

// tactus peer [--object NAME] [--mxt-port P] [--can-port P] ...: the simulated rig as networked
// devices in real time (the loopback rig's far end)
// tactus ati: the ATI board's identity, bit rate and base ID (host/ati_command.cc).
int AtiCommand(int argc, char** argv, const HostConfig& config);

int PeerCommand(int argc, char** argv, const HostConfig& config);
extern const char* const kPeerHelp;

}  // namespace tactus::host
