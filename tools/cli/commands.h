// The kestrel subcommands. Each takes the arguments after its name and returns the exit code:
// 0 success, 1 a load error or a broken tolerance, 2 a usage error, 3 a run that failed, 4 a run
// ended by an aircraft limit (schemas/README.md, "Exit codes").
#pragma once

#include <string>
#include <vector>

int command_run(const std::vector<std::string>& args);
int command_signals(const std::vector<std::string>& args);
int command_compare(const std::vector<std::string>& args);
int command_trim(const std::vector<std::string>& args);
int command_batch(const std::vector<std::string>& args);
int command_report(const std::vector<std::string>& args);
int command_plot(const std::vector<std::string>& args);
int command_validate(const std::vector<std::string>& args);
