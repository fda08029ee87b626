#pragma once
// mast worst: the worst-case search over a scenario's dispersions (cmd_worst.cpp). Returns the
// process exit status (commands.hpp).

#include <string>
#include <vector>

namespace mast::cli {

int cmd_worst(const std::vector<std::string>& args);

}  // namespace mast::cli
