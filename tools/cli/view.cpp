// `formsim view DIR`: DIR/view.html, the replay page of a finished run (view/view.hpp).
#include <memory>

#include "cli/subcommands.hpp"
#include "view/view.hpp"

namespace formsim::cli {

Subcommand addViewCommand(CLI::App& app) {
  struct Args {
    std::string dir;
    view::ViewOptions options;
  };
  auto a = std::make_shared<Args>();
  CLI::App* view = app.add_subcommand(
      "view", "write DIR/view.html: a self-contained page that replays a run in a browser (no network, no server)");
  view->add_option("dir", a->dir, "a run's output directory")->required();
  view->add_option("--max-poses", a->options.limits.max_poses,
                   "most robot poses in the page (kept time steps x robots, 10 bytes each; >= 2 x robots)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{2}, std::size_t{50000000}));
  view->add_flag("--quiet", a->options.quiet, "no summary on stderr");
  view->footer(view::layersHelp());
  return {view, [a] { return view::viewRun(a->dir, a->options); }, "formsim view out/passage"};
}

}  // namespace formsim::cli
