#pragma once
// gnuplot, the one audited place: how formsim runs it and how text reaches its scripts
// (docs/security.md). gnuplot scripts are code: a double-quoted string runs `backquoted`
// shell commands, and a newline ends a command. So no user string (a scenario or obstacle
// name, a failure message, a varied key, a path) is ever written into a script except through
// gnuplotString or gnuplotComment, and no path is written at all: gnuplot runs in the plots
// folder and the scripts name their data files relative to it.

#include <string>
#include <string_view>

namespace formsim {

/// A gnuplot string expression holding `text` as data, made of single-quoted literals: inside
/// single quotes gnuplot does no backquote substitution, no macro (@) expansion and no
/// backslash escapes. The only special character, the quote itself, is joined in as "'"
/// (it's gives 'it'."'".'s'), so the result is a string expression, usable wherever gnuplot
/// takes a string (set title, set label, an assignment). Control characters (newline
/// included, which would end the command) become a space and bytes that are not UTF-8
/// become '?', so the literal is always one line of valid UTF-8.
std::string gnuplotString(std::string_view text);

/// `text` made safe inside a `#` comment line of a script or data file: control characters
/// become spaces (a newline would start a line of code or data) and a trailing backslash is
/// dropped (gnuplot continues a comment that ends in one onto the next line).
std::string gnuplotComment(std::string_view text);

/// The program's full path (os::findProgram): `program` itself if it contains '/', else the
/// first executable of that name on PATH. Empty when there is none.
std::string findGnuplot(const std::string& program);

/// Runs `gnuplot --default-settings -e "outfile='OUTFILE'" SCRIPT` with the folder `dir_fd`
/// as its working folder (the script names its data files relative to it; display_dir names
/// it in messages), stdin and stdout /dev/null (os::spawn, no shell). --default-settings keeps
/// a user's ~/.gnuplot from changing the plots. `outfile` is passed through gnuplotString.
/// Throws PlotError with the script's name and gnuplot's error output (its last 2000 bytes)
/// when gnuplot cannot be started, exits with a non-zero status or is killed by a signal.
/// When `log_fd` >= 0 gnuplot's error output goes there instead (and is not in the message).
void runGnuplot(const std::string& gnuplot_path, int dir_fd, const std::string& display_dir, const std::string& script,
                const std::string& outfile, int log_fd = -1);

}  // namespace formsim
