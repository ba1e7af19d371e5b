#pragma once
// A whole file as text, for the commands that read back what a run wrote (metrics.json,
// sweep.json, run.json, exit_code): a file that is missing or unreadable reads as "", and
// the caller's parse then says what is wrong with it (an empty cell, an error naming the
// folder). Links are the caller's to refuse (docs/security.md): this only reads.

#include <string>

namespace formsim {

std::string readTextFile(const std::string& path);

}  // namespace formsim
