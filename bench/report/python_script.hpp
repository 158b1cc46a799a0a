#pragma once
// The report's charts are drawn by a Python script (bench/report/charts.py,
// matplotlib). This runs it as a child process with the arguments passed as
// they are, no shell in between, so no folder name can be misread.
#include <filesystem>
#include <string>
#include <vector>

#include "spec/catalogue.hpp"

namespace litbench {

// Debian's interpreter, whose python3-matplotlib scripts/common.sh installs;
// a python3 earlier on PATH (a pyenv, a venv) may lack it.
inline constexpr const char* python_interpreter = "/usr/bin/python3";

// bench/report/charts.py under the data root.
std::filesystem::path chart_script(const DataPaths& paths);

// Runs `python_interpreter script arguments...` sharing this process's stdout
// and stderr; returns its exit code. InputError when the script is missing,
// std::runtime_error when the interpreter cannot start or the script dies of a signal.
int run_python_script(const std::filesystem::path& script, const std::vector<std::string>& arguments);

}  // namespace litbench
