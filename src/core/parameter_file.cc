#include <granular/core/errors.h>
#include <granular/core/parameter_file.h>
#include <granular/io/json.h>

#include <deal.II/base/patterns.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <cctype>
#include <sstream>

namespace granular
{
  using dealii::ParameterHandler;
  namespace Patterns = dealii::Patterns;

  void declare_global_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("Scene", "", Patterns::Anything(),
                      "[-] The scene to run (see `granular --list-scenes`).");
    prm.declare_entry("Output directory", "", Patterns::Anything(),
                      "[-] Where the run writes its files; empty: output/<scene>. "
                      "Overridden by the --output command-line option.");
  }

  std::string value_for_message(const std::string &value, std::size_t keep)
  {
    if (value.size() <= keep + 20)
      return value;
    std::size_t cut = keep;
    while (cut > 0 && (static_cast<unsigned char>(value[cut]) & 0xC0) == 0x80) // not inside a UTF-8 character
      --cut;
    return value.substr(0, cut) + "\u2026 (" + std::to_string(value.size()) + " characters)";
  }

  std::string long_values_cut(const std::string &message)
  {
    constexpr std::size_t longest_word = 400; // longer than any path a message names
    std::string           out;
    for (std::size_t a = 0; a <= message.size();)
      {
        const std::size_t b    = std::min(message.find(' ', a), message.size());
        const std::string word = message.substr(a, b - a);
        out += (a ? " " : "") + (word.size() > longest_word ? value_for_message(word) : word);
        a = b + 1;
      }
    return out;
  }

  std::string clean_exception_message(const std::exception &e)
  {
    std::string text = e.what();
    const std::string marker = "Additional information:";
    const auto        pos    = text.find(marker);
    if (pos != std::string::npos)
      text = text.substr(pos + marker.size());
    const auto stack = text.find("Stacktrace:");
    if (stack != std::string::npos)
      text = text.substr(0, stack);
    // Collapse the indentation and line breaks deal.II adds.
    std::string out;
    bool        space = false;
    for (char c : text)
      {
        if (c == '\n' || c == ' ' || c == '\t')
          space = !out.empty();
        else
          {
            if (space)
              out += ' ';
            out += c;
            space = false;
          }
      }
    while (!out.empty() && (out.back() == '-' || out.back() == ' '))
      out.pop_back();
    return long_values_cut(out);
  }

  namespace
  {
    namespace fs = std::filesystem;

    // Every declaration as deal.II lists it: a subsection is an object, an
    // entry an object with "value", a deprecated spelling (declare_alias) an
    // object with "alias", the entry it stands for.
    io::Json declarations(const ParameterHandler &prm)
    {
      std::ostringstream s;
      prm.print_parameters(s, ParameterHandler::JSON);
      return io::Json::parse(s.str());
    }

    bool is_alias(const io::Json &node)
    {
      return node.type() == io::Json::Type::object && node.contains("alias");
    }

    // The entry `a` stands for if it names a deprecated spelling, else "".
    std::string alias_target(const ParameterHandler &prm, const Assignment &a)
    {
      const io::Json  all  = declarations(prm);
      const io::Json *node = &all;
      for (const auto &section : a.sections)
        {
          if (!node->contains(section))
            return "";
          node = &node->at(section);
        }
      return node->contains(a.entry) && is_alias(node->at(a.entry)) ? node->at(a.entry).at("alias").as_string()
                                                                     : "";
    }

    // A copy of a listing without the deprecated spellings.
    io::Json without_aliases(const io::Json &node)
    {
      if (node.type() != io::Json::Type::object)
        return node;
      io::Json out = io::Json::object();
      for (const auto &[name, child] : node.members())
        if (!is_alias(child))
          out[name] = without_aliases(child);
      return out;
    }

    std::string trim(const std::string &s)
    {
      const char *space = " \t\r\n\f\v"; // std::isspace, as deal.II trims
      const auto  a = s.find_first_not_of(space), b = s.find_last_not_of(space);
      return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
    }

    // The parsing below is by hand, not with std::regex: libstdc++'s regex
    // recurses once per character and overflowed the stack (exit 139) on a
    // value of ~30,000 characters.

    bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

    // True if `line` is `word` followed by a space and more.
    bool starts_with_word(const std::string &line, const std::string &word)
    {
      return line.size() > word.size() && line.compare(0, word.size(), word) == 0 && is_space(line[word.size()]);
    }

    // The value of `line` if it is "set NAME = value" (trimmed, tabs made spaces).
    std::optional<std::string> set_value(const std::string &line, const std::string &name)
    {
      if (!starts_with_word(line, "set"))
        return std::nullopt;
      std::size_t i = 3;
      while (i < line.size() && is_space(line[i]))
        ++i;
      if (line.compare(i, name.size(), name) != 0)
        return std::nullopt;
      for (i += name.size(); i < line.size() && is_space(line[i]);)
        ++i;
      if (i == line.size() || line[i] != '=')
        return std::nullopt;
      return trim(line.substr(i + 1));
    }

    // The whole text of a parameter file (`what`: "parameter file" or
    // "included file"). Refuses what is not an ordinary file of sensible
    // size before reading it: a directory, a device such as /dev/zero (which
    // would never end), a pipe, a file of megabytes. Reads at most the limit,
    // so a file that grows while read cannot hang the program either.
    std::string read_parameter_text(const fs::path &file, const std::string &what)
    {
      const std::string name = what + " '" + file.string() + "'";
      const auto        too_large = [&] {
        return InputError(name + " is larger than " + std::to_string(max_parameter_file_bytes >> 20) +
                          " MiB: not a parameter file");
      };
      std::error_code ec;
      const auto      status = fs::status(file, ec);
      if (!fs::exists(status))
        throw InputError(name + " does not exist");
      if (fs::is_directory(status))
        throw InputError(name + " is a directory, not a parameter file");
      if (!fs::is_regular_file(status))
        throw InputError(name + " is not a regular file (a device, pipe or socket cannot be a "
                         "parameter file)");
      if (const auto size = fs::file_size(file, ec); !ec && size > max_parameter_file_bytes)
        throw too_large();
      std::ifstream in(file, std::ios::binary);
      if (!in)
        throw InputError("cannot read " + name + " (no read permission?)");
      std::string text(max_parameter_file_bytes + 1, '\0');
      in.read(text.data(), std::streamsize(text.size()));
      text.resize(std::size_t(in.gcount()));
      if (text.size() > max_parameter_file_bytes)
        throw too_large();
      return text;
    }

    // The logical lines of a parameter file as deal.II sees them: trimmed, a
    // line ending in '\\' joined with the next, comments and tabs removed;
    // each with the number of its last physical line.
    std::vector<std::pair<int, std::string>> logical_lines(const std::string &text)
    {
      std::vector<std::pair<int, std::string>> lines;
      std::istringstream                       in(text);
      std::string                              joined;
      int                                      n = 0;
      for (std::string line; std::getline(in, line);)
        {
          ++n;
          line = trim(line);
          if (!line.empty() && line.back() == '\\')
            {
              joined += line.substr(0, line.size() - 1);
              continue;
            }
          line = joined + line;
          joined.clear();
          if (const auto hash = line.find('#'); hash != std::string::npos)
            line.erase(hash);
          for (auto &c : line)
            if (c == '\t')
              c = ' ';
          lines.emplace_back(n, trim(line));
        }
      return lines;
    }

    // Checks every file `file` includes, recursively, before deal.II opens
    // them (deal.II would recurse without end on a cycle and read a
    // directory as an empty file): each must be a readable regular file, and
    // no file may include itself, directly or through others. deal.II
    // resolves every `include` from the working directory, which
    // parse_parameter_file sets to `base` (the top-level file's directory).
    void check_includes(const fs::path &file, const std::string &text, const fs::path &base,
                        std::vector<fs::path> &chain, int &n_includes)
    {
      for (const auto &[line_no, line] : logical_lines(text))
        {
          if (line.rfind("include ", 0) != 0 && line.rfind("INCLUDE ", 0) != 0)
            continue;
          const std::string target = trim(line.substr(7));
          const std::string where  = file.string() + " line " + std::to_string(line_no) + ": include '" +
                                    target + "': ";
          if (target.empty())
            throw InputError(where + "no file named");
          if (++n_includes > max_includes)
            throw InputError(where + "more than " + std::to_string(max_includes) +
                             " includes in all; is a file included in a loop?");
          const fs::path path = fs::path(target).is_absolute() ? fs::path(target) : base / target;
          std::string    included;
          try
            {
              included = read_parameter_text(path, "included file");
            }
          catch (const InputError &e)
            {
              throw InputError(where + e.what());
            }
          const fs::path canonical = fs::weakly_canonical(path);
          for (const auto &c : chain)
            if (c == canonical)
              {
                std::string cycle;
                for (const auto &f : chain)
                  cycle += f.filename().string() + " -> ";
                throw InputError(where + "the file includes itself (" + cycle +
                                 canonical.filename().string() + ")");
              }
          chain.push_back(canonical);
          check_includes(path, included, base, chain, n_includes);
          chain.pop_back();
        }
    }
  } // namespace

  namespace
  {
    // "--set 'Section/Entry=value'" for messages, a long value cut.
    std::string override_for_message(const std::string &assignment)
    {
      const auto eq = assignment.find('=');
      return "--set '" +
             (eq == std::string::npos ? value_for_message(assignment)
                                      : assignment.substr(0, eq + 1) + value_for_message(assignment.substr(eq + 1))) +
             "'";
    }
  } // namespace

  Assignment parse_assignment(const std::string &assignment)
  {
    const std::string usage = override_for_message(assignment) + ": expected \"Section/Entry=value\"";
    const auto        eq    = assignment.find('=');
    if (eq == std::string::npos)
      throw InputError(usage);
    Assignment        a;
    const std::string path = trim(assignment.substr(0, eq));
    a.value                = trim(assignment.substr(eq + 1));
    std::stringstream ss(path);
    for (std::string part; std::getline(ss, part, '/');)
      a.sections.push_back(trim(part));
    if (path.empty() || path.back() == '/')
      throw InputError(usage + ", but no entry name is given before '='");
    for (const auto &part : a.sections)
      if (part.empty())
        throw InputError(usage + ", but a section name between '/' is empty");
    a.entry = a.sections.back();
    a.sections.pop_back();
    return a;
  }

  std::string find_scene_name(const std::filesystem::path   &file,
                              const std::vector<std::string> &overrides)
  {
    std::optional<std::string> from_overrides;
    for (const auto &o : overrides)
      if (const Assignment a = parse_assignment(o); a.sections.empty() && a.entry == "Scene")
        {
          if (a.value.empty())
            throw InputError(override_for_message(o) + ": no scene named (see `granular --list-scenes`)");
          from_overrides = a.value; // the last one wins, as when they are applied
        }
    const std::string text = read_parameter_text(file, "parameter file");
    if (from_overrides)
      return *from_overrides;
    int              depth = 0, scene_line = 0;
    std::string      scene;
    for (const auto &[line_no, line] : logical_lines(text))
      {
        if (starts_with_word(line, "subsection"))
          ++depth;
        else if (line == "end")
          --depth;
        else if (const auto value = set_value(line, "Scene"); depth == 0 && value)
          {
            if (scene_line == 0)
              {
                scene      = *value;
                scene_line = line_no;
              }
            else if (*value != scene)
              throw InputError(file.string() + " line " + std::to_string(line_no) + ": a second 'set Scene = " +
                               value_for_message(*value) + "' after 'set Scene = " + value_for_message(scene) +
                               "' in line " + std::to_string(scene_line) +
                               "; a file runs one scene, keep one of the lines");
          }
      }
    if (scene.empty())
      throw InputError(file.string() + ": no top-level 'set Scene = NAME' line "
                       "(see `granular --list-scenes`)");
    return scene;
  }

  void apply_override(ParameterHandler &prm, const std::string &assignment)
  {
    const Assignment  a       = parse_assignment(assignment);
    const std::string shown   = override_for_message(assignment);
    int               entered = 0;
    try
      {
        for (const auto &section : a.sections)
          {
            prm.enter_subsection(section);
            ++entered;
          }
        prm.get(a.entry); // throws if undeclared
        const std::string target = alias_target(prm, a);
        if (!target.empty())
          std::cerr << "granular: warning: " << shown << ": '" << a.entry
                    << "' is the old name of '" << target
                    << "'; it is still read in this release and will be removed in the next"
                    << std::endl;
        prm.set(a.entry, a.value);
      }
    catch (const std::exception &e)
      {
        for (; entered > 0; --entered)
          prm.leave_subsection();
        throw InputError(shown + ": " + clean_exception_message(e));
      }
    for (; entered > 0; --entered)
      prm.leave_subsection();
    check_parameter_values(prm, shown);
  }

  namespace
  {
    /// Directory of the last parameter file parsed (for input_file_path).
    std::filesystem::path &parameter_file_directory()
    {
      static std::filesystem::path dir;
      return dir;
    }
  } // namespace

  std::filesystem::path input_file_path(const std::string &value, const std::string &entry)
  {
    const std::filesystem::path given(value);
    std::filesystem::path       found = given;
    if (given.is_relative() && !parameter_file_directory().empty() &&
        std::filesystem::exists(parameter_file_directory() / given))
      found = parameter_file_directory() / given;
    if (!std::filesystem::is_regular_file(found))
      throw InputError(entry + ": file '" + value + "' not found (relative paths are taken from the parameter "
                       "file's directory '" + parameter_file_directory().string() + "', then from the working "
                       "directory)");
    return found;
  }

  void parse_parameter_file(ParameterHandler               &prm,
                            const std::filesystem::path    &file,
                            const std::vector<std::string> &overrides)
  {
    const fs::path directory = fs::absolute(file).parent_path();
    parameter_file_directory() = directory;
    const std::string     text = read_parameter_text(file, "parameter file");
    std::vector<fs::path> chain{fs::weakly_canonical(file)};
    int                   n_includes = 0;
    check_includes(file, text, directory, chain, n_includes);
    // deal.II resolves `include` relative to the working directory; parse
    // from the file's own directory so fragments next to it are found.
    const auto cwd = fs::current_path();
    fs::current_path(directory);
    try
      {
        std::istringstream in(text);
        prm.parse_input(in, file.string());
      }
    catch (const std::exception &e)
      {
        fs::current_path(cwd);
        throw InputError(clean_exception_message(e));
      }
    fs::current_path(cwd);
    check_parameter_values(prm, file.string());
    for (const auto &o : overrides)
      apply_override(prm, o);
  }

  std::string parameters_as_json(const ParameterHandler &prm)
  {
    std::ostringstream s;
    prm.print_parameters(s, ParameterHandler::ShortJSON);
    return without_aliases(io::Json::parse(s.str())).dump();
  }

  namespace
  {
    struct EntryInfo
    {
      std::string name, value, default_value, pattern, documentation;
    };

    EntryInfo entry_info(const std::string &name, const io::Json &e)
    {
      auto text = [&](const char *key) { return e.contains(key) ? e.at(key).as_string() : std::string(); };
      return {name, text("value"), text("default_value"), text("pattern_description"), text("documentation")};
    }

    // Visits the declarations (deal.II's JSON listing) depth first: entries of a
    // section first, then its subsections.
    template <typename OnSection, typename OnEntry, typename OnEnd>
    void walk(const io::Json &node, const std::vector<std::string> &path, OnSection &&on_section,
              OnEntry &&on_entry, OnEnd &&on_end)
    {
      on_section(path);
      for (const auto &[name, child] : node.members())
        if (child.contains("value"))
          on_entry(path, entry_info(name, child));
      for (const auto &[name, child] : node.members())
        if (!child.contains("value") && !is_alias(child))
          {
            auto sub = path;
            sub.push_back(name);
            walk(child, sub, on_section, on_entry, on_end);
          }
      on_end(path);
    }

    std::string join(const std::vector<std::string> &path)
    {
      std::string out;
      for (const auto &p : path)
        out += (out.empty() ? "" : " / ") + p;
      return out;
    }
  } // namespace

  namespace
  {
    // The length of the number written at value[i] ([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?,
    // as in "1e-310", "-.5", "3"), 0 if none starts there.
    std::size_t number_length(const std::string &value, std::size_t i)
    {
      const auto digits = [&](std::size_t j) {
        while (j < value.size() && std::isdigit(static_cast<unsigned char>(value[j])))
          ++j;
        return j;
      };
      const std::size_t start = i;
      if (i < value.size() && (value[i] == '-' || value[i] == '+'))
        ++i;
      std::size_t j = digits(i);
      if (j > i)
        j = j < value.size() && value[j] == '.' ? digits(j + 1) : j;
      else if (i < value.size() && value[i] == '.' && digits(i + 1) > i + 1)
        j = digits(i + 1);
      else
        return 0;
      if (j < value.size() && (value[j] == 'e' || value[j] == 'E'))
        {
          std::size_t k = j + 1;
          if (k < value.size() && (value[k] == '-' || value[k] == '+'))
            ++k;
          if (digits(k) > k)
            j = digits(k);
        }
      return j - start;
    }

    // The numbers written in `value`, and whether it holds nothing else
    // but separators (" ,;:", as in "0, 0, -9.81").
    std::vector<std::string> numbers_in(const std::string &value, bool &numbers_only)
    {
      std::vector<std::string> numbers;
      numbers_only = true;
      for (std::size_t i = 0; i < value.size();)
        if (const std::size_t n = number_length(value, i); n > 0)
          numbers.push_back(value.substr(i, n)), i += n;
        else
          {
            numbers_only = numbers_only && (is_space(value[i]) || value[i] == ',' || value[i] == ';' || value[i] == ':');
            ++i;
          }
      numbers_only = numbers_only && !numbers.empty();
      return numbers;
    }
  } // namespace

  void check_parameter_values(const ParameterHandler &prm, const std::string &source)
  {
    walk(declarations(prm), {}, [](const std::vector<std::string> &) {},
         [&](const std::vector<std::string> &path, const EntryInfo &e) {
           auto entry = path;
           entry.push_back(e.name);
           std::string name;
           for (const auto &p : entry)
             name += (name.empty() ? "" : "/") + p;
           const std::string where = source + ": " + name + " = '" + value_for_message(e.value) + "': ";
           // deal.II does not check a value with '{' against the pattern
           // (its syntax for parameter loops, which granular does not use).
           if (e.value.find('{') != std::string::npos)
             throw InputError(where + "'{' is not allowed in a value; allowed values: " + e.pattern);
           bool       numbers_only = false;
           const auto numbers      = numbers_in(e.value, numbers_only);
           if (e.pattern.find("Double") == std::string::npos && !numbers_only)
             return;
           for (const std::string &token : numbers)
             {
               if (token.size() > max_number_characters)
                 throw InputError(where + "a number of " + std::to_string(token.size()) +
                                  " characters is too long to be a number here (at most " +
                                  std::to_string(max_number_characters) + "; a double holds 17 significant "
                                  "digits); allowed values: " + e.pattern);
               errno          = 0;
               const double x = std::strtod(token.c_str(), nullptr);
               if (errno == ERANGE)
                 throw InputError(where + token + (std::abs(x) < 1 ? " is below" : " is beyond") +
                                  " the range of a double (nonzero magnitudes 2.2e-308 to "
                                  "1.8e308); allowed values: " + e.pattern);
             }
         },
         [](const std::vector<std::string> &) {});
  }

  std::string parameters_as_markdown(const ParameterHandler &prm, const std::string &scene,
                                     const std::string &description)
  {
    std::string out = "# Parameters of scene `" + scene + "`\n\n" + description +
                      "\n\nGenerated by `granular --print-parameters " + scene +
                      " --format markdown`; do not edit by hand. Units are in brackets at the "
                      "start of each description.\n";
    bool header_pending = false;
    walk(declarations(prm), {},
         [&](const std::vector<std::string> &) { header_pending = true; },
         [&](const std::vector<std::string> &path, const EntryInfo &e) {
           if (header_pending)
             out += "\n## " + (path.empty() ? std::string("Top level") : join(path)) +
                    "\n\n| entry | default | allowed values | description |\n|---|---|---|---|\n";
           header_pending = false;
           std::string pattern = e.pattern;
           for (auto &c : pattern)
             if (c == '|')
               c = '/';
           out += "| `" + e.name + "` | `" + e.default_value + "` | " + pattern + " | " +
                  e.documentation + " |\n";
         },
         [&](const std::vector<std::string> &) {});
    return out;
  }

  std::string parameters_as_listing(const ParameterHandler &prm)
  {
    std::string out = "# Parameters: name, default value, allowed values, documentation.\n"
                      "# Units are given in brackets at the start of each documentation.\n";
    walk(declarations(prm), {},
         [&](const std::vector<std::string> &path) {
           if (!path.empty())
             out += "\n" + std::string(2 * (path.size() - 1), ' ') + "subsection " + path.back() + "\n";
         },
         [&](const std::vector<std::string> &path, const EntryInfo &e) {
           const std::string pad(2 * path.size(), ' ');
           out += pad + "# " + e.documentation + "\n" + pad + "# allowed: " + e.pattern + "\n" +
                  pad + "set " + e.name + " = " + e.default_value + "\n";
         },
         [&](const std::vector<std::string> &path) {
           if (!path.empty())
             out += std::string(2 * (path.size() - 1), ' ') + "end\n";
         });
    return out;
  }
} // namespace granular
