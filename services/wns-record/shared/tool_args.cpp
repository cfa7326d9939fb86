#include "tool_args.hpp"

namespace wns::raw {

std::vector<std::string> normalize_args(int argc, char** argv, const std::set<std::string>& booleans,
                                        const std::vector<std::string>& positional_flags) {
  std::vector<std::string> out;
  if (argc > 0) out.emplace_back(argv[0]);
  std::size_t next_positional = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool is_flag = a.size() > 1 && a[0] == '-';
    if (!is_flag) {
      if (next_positional < positional_flags.size()) out.push_back(positional_flags[next_positional++]);
      out.push_back(a);  // an unexpected positional stays and the parser names it
      continue;
    }
    out.push_back(a);
    if (a == "--help" || a == "-h" || a == "--version") continue;
    const bool next_is_value = i + 1 < argc && !(std::string(argv[i + 1]).rfind("--", 0) == 0);
    if (booleans.count(a) != 0) {
      if (next_is_value && (std::string(argv[i + 1]) == "true" || std::string(argv[i + 1]) == "false")) {
        out.emplace_back(argv[++i]);
      } else {
        out.emplace_back("true");
      }
    } else if (i + 1 < argc) {
      out.emplace_back(argv[++i]);
    }
  }
  return out;
}

std::vector<char*> as_argv(std::vector<std::string>& args) {
  std::vector<char*> v;
  for (std::string& s : args) v.push_back(s.data());
  v.push_back(nullptr);
  return v;
}

}  // namespace wns::raw
