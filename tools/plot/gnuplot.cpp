#include "plot/gnuplot.hpp"

#include <sys/wait.h>

#include <csignal>
#include <optional>

#include <thread>
#include <vector>

#include "os/process.hpp"
#include "plot/error.hpp"

namespace formsim {

namespace {

constexpr std::size_t kErrorKeep = 2000;  // bytes of gnuplot's stderr kept for the message

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s.empty() ? "(no error output)" : s;
}

// Length of the UTF-8 sequence starting at s[i] (1..4), 0 when it is not one.
std::size_t utf8Length(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((b(i + k) & 0xc0) != 0x80) return 0;
  if (n == 2 && c < 0xc2) return 0;                           // overlong
  if (n == 3 && c == 0xe0 && b(i + 1) < 0xa0) return 0;       // overlong
  if (n == 3 && c == 0xed && b(i + 1) >= 0xa0) return 0;      // surrogates
  if (n == 4 && (c > 0xf4 || (c == 0xf0 && b(i + 1) < 0x90) || (c == 0xf4 && b(i + 1) >= 0x90))) return 0;
  return n;
}

// One line of valid UTF-8 with no control characters.
std::string plainLine(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const std::size_t n = utf8Length(text, i);
    if (n == 0) {
      out += '?';
      ++i;
    } else if (n == 1 && (c < 0x20 || c == 0x7f)) {
      out += ' ';
      ++i;
    } else if (n == 2 && c == 0xc2 && static_cast<unsigned char>(text[i + 1]) < 0xa0) {
      out += ' ';  // C1 control characters (U+0080..U+009F)
      i += 2;
    } else {
      out.append(text.substr(i, n));
      i += n;
    }
  }
  return out;
}

}  // namespace

std::string gnuplotString(std::string_view text) {
  // gnuplot 5.4 mis-scans a doubled quote right after the opening one (a literal that starts
  // with two quotes is an error), so a quote is joined in as the double-quoted one-character
  // string "'" instead (no backquote in it: nothing to substitute).
  std::string q = "'";
  for (const char c : plainLine(text)) {
    if (c == '\'') {
      q += "'.\"'\".'";
    } else {
      q += c;
    }
  }
  return q + "'";
}

std::string gnuplotComment(std::string_view text) {
  std::string s = plainLine(text);
  while (!s.empty() && (s.back() == '\\' || s.back() == ' ')) s.pop_back();
  return s;
}

std::string findGnuplot(const std::string& program) { return os::findProgram(program); }

void runGnuplot(const std::string& gnuplot_path, int dir_fd, const std::string& display_dir, const std::string& script,
                const std::string& outfile, int log_fd) {
  const std::vector<std::string> args = {"gnuplot", "--default-settings", "-e", "outfile=" + gnuplotString(outfile),
                                         script};
  os::SpawnOptions o;
  o.in = os::Stream::null();
  o.out = os::Stream::null();
  o.err = log_fd >= 0 ? os::Stream::file(log_fd) : os::Stream::pipe();
  o.cwd_fd = dir_fd;
  os::Child child;
  try {
    child = os::spawn(gnuplot_path, args, o);
  } catch (const os::SpawnError& e) {
    throw PlotError(std::string(e.what()) + " for " + display_dir + "/" + script);
  }
  // Read stderr to its end (gnuplot exits and closes it), keeping the tail; a stop request
  // meanwhile ends gnuplot (its temporary picture is the caller's to remove).
  std::optional<std::string> errors = std::string();
  if (child.stderrFd() >= 0) errors = os::readTailUnlessStopped(child.stderrFd(), kErrorKeep);
  std::optional<int> waited;
  if (errors) waited = os::waitUnlessStopped(child);
  if (!waited) {
    child.kill(SIGTERM);
    child.wait();
    throw ReadStopped("gnuplot stopped for " + display_dir + "/" + script + ": a stop was requested");
  }
  const int status = *waited;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    // posix_spawn reports a failed exec of the child as exit status 127.
    throw PlotError("gnuplot failed (" + os::describeStatus(status) + ") running " + display_dir + "/" + script +
                    (log_fd >= 0 ? std::string() : ": " + trimmed(*errors)));
  }
}

}  // namespace formsim
