#pragma once
// Running gnuplot on a script, for `formsim plot`.

#include <string>

namespace formsim {

/// The program's full path: `program` itself if it contains '/', else the first executable
/// regular file of that name in the folders of PATH (an empty entry is the current folder).
/// Empty when there is none.
std::string findGnuplot(const std::string& program);

/// Runs `gnuplot --default-settings -e "outfile='OUTFILE'" SCRIPT` with `dir` as its working
/// folder (the script names its data files relative to it), stdin and stdout /dev/null.
/// --default-settings keeps a user's ~/.gnuplot from changing the plots. Throws PlotError
/// with the script's name and gnuplot's error output (its last 2000 bytes) when gnuplot
/// cannot be started, exits with a non-zero status or is killed by a signal.
/// `outfile` must not contain a single quote (checked: std::invalid_argument).
void runGnuplot(const std::string& gnuplot_path, const std::string& dir, const std::string& script,
                const std::string& outfile);

}  // namespace formsim
