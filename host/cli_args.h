// What the commands share for reading their options: the failure line, whole-text number
// parsing (finite, in range, nothing trailing), comma-separated lists.
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace tactus::host::cli {

// Parses a command's options with CLI11: argv[1] is the command's name, its options follow.
// Returns -1 to go on, 0 after printing --help, 2 after printing "tactus <command>: <what
// CLI11 found>" for bad usage.
int Parse(CLI::App& app, int argc, char** argv, const char* command);

// Prints "tactus <command>: <message>" on standard error; returns 2 (bad usage or input).
int Fail(const char* command, const std::string& message);
// The whole text as a finite number.
bool ParseDouble(const std::string& text, double& value);
// The whole text as an integer in [lo, hi].
bool ParseLong(const std::string& text, long lo, long hi, long& value);
// "a,b,c": every part a finite number (at least one). `values` only changes on success.
bool ParseDoubles(const std::string& text, std::vector<double>& values);

}  // namespace tactus::host::cli
