// What the commands share for reading their options: the failure line, whole-text number
// parsing (finite, in range, nothing trailing), comma-separated lists.
#pragma once

#include <string>
#include <vector>

namespace tactus::host::cli {

// Prints "tactus <command>: <message>" on standard error; returns 2 (bad usage or input).
int Fail(const char* command, const std::string& message);
// The whole text as a finite number.
bool ParseDouble(const std::string& text, double& value);
// The whole text as an integer in [lo, hi].
bool ParseLong(const std::string& text, long lo, long hi, long& value);
// "a,b,c": every part a finite number (at least one). `values` only changes on success.
bool ParseDoubles(const std::string& text, std::vector<double>& values);

}  // namespace tactus::host::cli
