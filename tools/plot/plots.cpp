#include "plot/plots.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "plot/gnuplot.hpp"
#include "plot/run_reader.hpp"
#include "plot/scripts.hpp"

namespace formsim {

namespace {

namespace fs = std::filesystem;

// tmp + rename, so that no data file or script is ever seen half-written.
void writeWhole(const fs::path& path, const std::string& content) {
  const fs::path tmp = path.string() + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw PlotError("cannot write " + path.string() + ": " + std::strerror(errno));
  const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const int write_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    const int e = written ? errno : write_errno;
    std::remove(tmp.c_str());
    throw PlotError("cannot write " + path.string() + ": " + std::strerror(e));
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw PlotError("cannot write " + path.string() + ": " + ec.message());
  }
}

void removeQuietly(const fs::path& p) {
  std::error_code ec;
  fs::remove(p, ec);
}

}  // namespace

PlotResult writePlots(const std::string& run_dir, const PlotOptions& options) {
  validatePlotOptions(options);
  std::string gnuplot = findGnuplot(options.gnuplot);
  if (gnuplot.empty()) {
    throw GnuplotNotFoundError("formsim plot needs the gnuplot program, and '" + options.gnuplot +
                               "' is not " + (options.gnuplot.find('/') == std::string::npos ? "on PATH" : "an executable file") +
                               ": install the Debian package gnuplot-nox (apt-get install gnuplot-nox)");
  }
  gnuplot = fs::absolute(gnuplot).string();  // gnuplot runs in DIR/plots: a relative path would break

  const RunData data = readRun(run_dir, options.max_points);

  const fs::path plots = fs::path(run_dir) / "plots";
  std::error_code ec;
  fs::create_directories(plots, ec);
  if (ec || !fs::is_directory(plots)) {
    throw PlotError("cannot create " + plots.string() + ": " + (ec ? ec.message() : "not a folder"));
  }
  for (const PlotFile& f : plotFiles(data, options)) writeWhole(plots / f.name, f.content);

  const std::vector<std::string>& stems = plotScriptStems();
  auto tmpOf = [&](const std::string& stem) { return plots / (stem + ".png.tmp"); };
  try {
    for (const std::string& stem : stems) {
      removeQuietly(tmpOf(stem));
      runGnuplot(gnuplot, plots.string(), stem + ".gp", stem + ".png.tmp");
      std::error_code size_ec;
      const auto size = fs::file_size(tmpOf(stem), size_ec);
      if (size_ec || size == 0) {
        throw PlotError("gnuplot ran " + (plots / (stem + ".gp")).string() + " but wrote no picture to " +
                        tmpOf(stem).string());
      }
    }
    PlotResult result;
    for (const std::string& stem : stems) {
      const fs::path png = plots / (stem + ".png");
      fs::rename(tmpOf(stem), png, ec);
      if (ec) throw PlotError("cannot rename " + tmpOf(stem).string() + " to " + png.string() + ": " + ec.message());
      result.pngs.push_back(png.string());
    }
    result.trajectory_steps = data.trajectory_steps;
    result.plotted_steps = data.trajectory.size();
    return result;
  } catch (...) {
    for (const std::string& stem : stems) removeQuietly(tmpOf(stem));
    throw;
  }
}

int plotRun(const std::string& run_dir, const PlotOptions& options) {
  try {
    const PlotResult r = writePlots(run_dir, options);
    if (!options.quiet) {
      std::fprintf(stderr, "formsim: plots of %s (%zu of %lld recorded steps per robot) in %s\n", run_dir.c_str(),
                   r.plotted_steps, static_cast<long long>(r.trajectory_steps),
                   (fs::path(run_dir) / "plots").string().c_str());
    }
    return 0;
  } catch (const RunReadError& e) {
    std::fprintf(stderr, "formsim: plot: %s\n", e.what());
    return 2;
  } catch (const GnuplotNotFoundError& e) {
    std::fprintf(stderr, "formsim: plot: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "formsim: plot: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formsim: plot: %s\n", e.what());
    return 1;
  }
}

}  // namespace formsim
