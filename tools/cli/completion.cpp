// The bash completion script, written from the application itself (cli/application.hpp): the
// subcommands and, per subcommand, its options; after an option that takes a value, and for
// positional arguments, file names.
#include <string>

#include "cli/application.hpp"

namespace formsim::cli {

namespace {

std::string join(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

/// Every spelling of the options of `app` (-h and --help included); `valued` receives those
/// that take a value.
std::vector<std::string> optionNames(const CLI::App& app, std::vector<std::string>& valued) {
  std::vector<std::string> all;
  for (const CLI::Option* o : app.get_options()) {
    if (o->get_positional()) continue;
    std::vector<std::string> spellings;
    for (const std::string& s : o->get_snames()) spellings.push_back("-" + s);
    for (const std::string& l : o->get_lnames()) spellings.push_back("--" + l);
    for (const std::string& s : spellings) {
      all.push_back(s);
      if (o->get_items_expected_max() > 0) valued.push_back(s);
    }
  }
  return all;
}

}  // namespace

std::string bashCompletion(const Application& application) {
  std::vector<std::string> valued;
  const std::vector<std::string> top = optionNames(application.app, valued);
  std::string s =
      "# bash completion for formsim: its commands and each command's options.\n"
      "# Generated from the program by formsim_completion at build time; installed as\n"
      "# share/bash-completion/completions/formsim.\n"
      "_formsim() {\n"
      "  local cur=\"${COMP_WORDS[COMP_CWORD]}\" prev=\"${COMP_WORDS[COMP_CWORD-1]}\"\n"
      "  local commands=\"" + join(application.names) + "\"\n"
      "  local cmd=\"\" i\n"
      "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
      "    case \" $commands \" in *\" ${COMP_WORDS[i]} \"*) cmd=\"${COMP_WORDS[i]}\"; break ;; esac\n"
      "  done\n"
      "  local opts=\"\" valued=\"\"\n"
      "  case \"$cmd\" in\n"
      "    \"\") opts=\"" + join(top) + "\" ;;\n";
  for (const Subcommand& sub : application.subcommands) {
    std::vector<std::string> v;
    const std::vector<std::string> names = optionNames(*sub.app, v);
    s += "    " + sub.app->get_name() + ") opts=\"" + join(names) + "\" valued=\"" + join(v) + "\" ;;\n";
  }
  s += "  esac\n"
       "  if [[ -n \"$valued\" && \" $valued \" == *\" $prev \"* ]]; then\n"
       "    COMPREPLY=($(compgen -f -- \"$cur\"))\n"
       "  elif [[ \"$cur\" == -* ]]; then\n"
       "    COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\"))\n"
       "  elif [[ -z \"$cmd\" || \"$cmd\" == help ]]; then\n"
       "    COMPREPLY=($(compgen -W \"$commands\" -- \"$cur\"))\n"
       "  else\n"
       "    COMPREPLY=($(compgen -f -- \"$cur\"))\n"
       "  fi\n"
       "}\n"
       "complete -o filenames -o bashdefault -F _formsim formsim\n";
  return s;
}

}  // namespace formsim::cli
