#include <granular/core/errors.h>
#include <granular/core/parameter_file.h>
#include <granular/io/json.h>

#include <deal.II/base/patterns.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <cctype>
#include <sstream>
#include <stdexcept>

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

    // The physical lines of a text, as std::getline splits them.
    std::vector<std::string> physical_lines(const std::string &text)
    {
      std::vector<std::string> lines;
      std::istringstream       in(text);
      for (std::string line; std::getline(in, line);)
        lines.push_back(std::move(line));
      return lines;
    }

    // One logical line of a parameter file as deal.II sees it: trimmed, a
    // line ending in '\\' joined with the next, comments and tabs removed;
    // with the numbers of its first and last physical line.
    struct LogicalLine
    {
      int         first, last;
      std::string text;
    };

    // The logical lines of a file's physical lines. A continuation still
    // open at the end of the file is a line of its own, as deal.II scans it.
    std::vector<LogicalLine> logical_lines(const std::vector<std::string> &physical)
    {
      std::vector<LogicalLine> lines;
      std::string              joined;
      int                      first = 1;
      const auto               add   = [&](int last, std::string line) {
        if (const auto hash = line.find('#'); hash != std::string::npos)
          line.erase(hash);
        for (auto &c : line)
          if (c == '\t')
            c = ' ';
        lines.push_back({first, last, trim(line)});
        first = last + 1;
      };
      for (int n = 1; n <= int(physical.size()); ++n)
        {
          const std::string line = trim(physical[n - 1]);
          if (!line.empty() && line.back() == '\\')
            joined += line.substr(0, line.size() - 1);
          else
            {
              add(n, joined + line);
              joined.clear();
            }
        }
      if (first <= int(physical.size()))
        add(int(physical.size()), joined);
      return lines;
    }

    std::vector<LogicalLine> logical_lines(const std::string &text) { return logical_lines(physical_lines(text)); }

    bool is_include(const std::string &line) { return line.rfind("include ", 0) == 0 || line.rfind("INCLUDE ", 0) == 0; }

    // A parameter file with every `include` replaced by the text of the
    // file it names, for deal.II to parse as one; and where each of its
    // lines came from, so that a message about line n of the text can name
    // the file and line the user wrote.
    class ExpandedText
    {
    public:
      std::string text;

      // Appends lines [from, to) of `physical` (1-based), line `from` being
      // line `from` of `file`. `open_end`: the file's last line ends in a
      // continuation, which deal.II ends with the file; it must not join
      // the line that follows the include.
      void append(const fs::path &file, const std::vector<std::string> &physical, int from, int to, bool open_end)
      {
        if (from >= to)
          return;
        segments.push_back({n_lines + 1, file, from});
        for (int n = from; n < to; ++n)
          {
            std::string line = physical[n - 1];
            if (open_end && n == int(physical.size()))
              {
                line = trim(line);
                line.pop_back(); // the '\\'
              }
            text += line;
            text += '\n';
          }
        n_lines += to - from;
        if (text.size() > max_expanded_parameter_bytes)
          throw InputError(file.string() + " line " + std::to_string(to - 1) + ": the parameter file with its "
                           "included files is larger than " + std::to_string(max_expanded_parameter_bytes >> 20) +
                           " MiB; is a large file included many times?");
      }

      // `message` (deal.II's) with its "Line <n> of file <top" naming, for
      // line n of the text, the file and line it came from.
      std::string located(const std::string &message, const std::string &top) const
      {
        const std::string line_tag = "Line <", file_tag = "> of file <" + top;
        const auto        a        = message.find(line_tag);
        if (a == std::string::npos)
          return message;
        const auto b = message.find_first_not_of("0123456789", a + line_tag.size());
        if (b == a + line_tag.size() || b == std::string::npos || message.compare(b, file_tag.size(), file_tag) != 0)
          return message;
        const int      n = std::atoi(message.c_str() + a + line_tag.size());
        const Segment *s = segment_of(n);
        if (!s)
          return message;
        return message.substr(0, a) + line_tag + std::to_string(s->line + (n - s->first)) + "> of file <" +
               s->file.string() + message.substr(b + file_tag.size());
      }

      // The file that line n of the text came from (empty if none).
      fs::path file_of_line(int n) const
      {
        const Segment *s = segment_of(n);
        return s ? s->file : fs::path();
      }

    private:
      // From line `first` of the text on, the lines of `file` from `line` on.
      struct Segment
      {
        int      first;
        fs::path file;
        int      line;
      };
      const Segment *segment_of(int n) const
      {
        auto s = segments.rbegin();
        while (s != segments.rend() && s->first > n)
          ++s;
        return s == segments.rend() ? nullptr : &*s;
      }
      std::vector<Segment> segments;
      int                  n_lines = 0;
    };

    // Refuses an included file whose `subsection` and `end` lines do not
    // pair up within it: deal.II read each included file on its own and
    // refused those, and in one text such a file would silently move the
    // lines after its include into another subsection.
    void check_subsections_closed(const fs::path &file, const std::vector<LogicalLine> &lines)
    {
      std::vector<const LogicalLine *> open;
      for (const auto &l : lines)
        if (starts_with_word(l.text, "subsection") || starts_with_word(l.text, "SUBSECTION"))
          open.push_back(&l);
        else if (l.text.rfind("end", 0) == 0 || l.text.rfind("END", 0) == 0)
          {
            if (open.empty())
              throw InputError(file.string() + " line " + std::to_string(l.last) +
                               ": 'end' closes a subsection this included file did not open; an included "
                               "file must close the subsections it opens, and only those");
            open.pop_back();
          }
      if (!open.empty())
        throw InputError(file.string() + " line " + std::to_string(open.back()->last) + ": '" + open.back()->text +
                         "' is not closed by an 'end' in this file; an included file must close the "
                         "subsections it opens, and only those");
    }

    // Appends `file` (whose text is `text`) to `out`, every file it
    // includes in place of its include line, recursively. A relative
    // include is taken from the directory of the file that holds the
    // include line. Each included file must be a readable regular file (no
    // directory, device or pipe) whose subsections close within it, and no
    // file may include itself, directly or through others (`chain`: the
    // files being expanded, canonical).
    void expand_includes(const fs::path &file, const std::string &text, bool included, std::vector<fs::path> &chain,
                         int &n_includes, ExpandedText &out)
    {
      const std::vector<std::string> physical = physical_lines(text);
      const std::vector<LogicalLine> lines    = logical_lines(physical);
      if (included)
        check_subsections_closed(file, lines);
      const bool open_end =
        !physical.empty() && !trim(physical.back()).empty() && trim(physical.back()).back() == '\\';
      int next = 1; // the first physical line not appended yet
      for (const auto &l : lines)
        {
          if (!is_include(l.text))
            continue;
          const std::string target = trim(l.text.substr(7));
          const std::string where  = file.string() + " line " + std::to_string(l.last) + ": include '" + target +
                                    "': ";
          if (target.empty())
            throw InputError(where + "no file named");
          if (++n_includes > max_includes)
            throw InputError(where + "more than " + std::to_string(max_includes) +
                             " includes in all; is a file included in a loop?");
          const fs::path path = fs::path(target).is_absolute() ? fs::path(target) : file.parent_path() / target;
          std::string    fragment;
          try
            {
              fragment = read_parameter_text(path, "included file");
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
                throw InputError(where + "the file includes itself (" + cycle + canonical.filename().string() +
                                 ")");
              }
          out.append(file, physical, next, l.first, false);
          next = l.last + 1;
          chain.push_back(canonical);
          expand_includes(path, fragment, true, chain, n_includes, out);
          chain.pop_back();
        }
      out.append(file, physical, next, int(physical.size()) + 1, open_end);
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
    for (const auto &[first, line_no, line] : logical_lines(text))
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

  namespace
  {
    /// Directory of the last parameter file parsed (for input_file_path).
    std::filesystem::path &parameter_file_directory()
    {
      static std::filesystem::path dir;
      return dir;
    }

    /// The file whose `set` line gave each entry ("Section/Entry") its
    /// value in the last parameter file parsed, included files resolved;
    /// an entry set on the command line is not in it.
    std::map<std::string, fs::path> &entry_source_files()
    {
      static std::map<std::string, fs::path> files;
      return files;
    }

    /// Fills entry_source_files() from the expanded text (the last `set` wins).
    void record_entry_sources(const ExpandedText &expanded)
    {
      auto &files = entry_source_files();
      files.clear();
      std::vector<std::string> sections;
      for (const auto &l : logical_lines(physical_lines(expanded.text)))
        if (starts_with_word(l.text, "subsection"))
          sections.push_back(trim(l.text.substr(10)));
        else if (l.text == "end" && !sections.empty())
          sections.pop_back();
        else if (starts_with_word(l.text, "set") && l.text.find('=') != std::string::npos)
          {
            std::string key;
            for (const auto &section : sections)
              key += section + "/";
            files[key + trim(l.text.substr(3, l.text.find('=') - 3))] = expanded.file_of_line(l.first);
          }
    }

    std::string joined(const std::vector<std::string> &parts)
    {
      std::string out;
      for (const auto &p : parts)
        out += (out.empty() ? "" : "/") + p;
      return out;
    }
  } // namespace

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
        std::vector<std::string> key = a.sections;
        key.push_back(a.entry);
        entry_source_files().erase(joined(key)); // from the command line now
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


  std::filesystem::path input_file_path(const std::string &value, const std::string &entry)
  {
    // A relative path is read from the directory of the file that set the
    // entry (an included file's own), else the top-level file's.
    const auto                  source = entry_source_files().find(entry);
    const std::filesystem::path dir    = source != entry_source_files().end() && !source->second.empty() ?
                                           fs::absolute(source->second).parent_path() :
                                           parameter_file_directory();
    const std::filesystem::path given(value);
    std::filesystem::path       found = given;
    if (given.is_relative() && !dir.empty() && std::filesystem::exists(dir / given))
      found = dir / given;
    if (!std::filesystem::is_regular_file(found))
      throw InputError(entry + ": file '" + value + "' not found (relative paths are taken from the directory '" +
                       dir.string() + "' of the parameter file that sets it, then from the working directory)");
    return found;
  }

  void parse_parameter_file(ParameterHandler               &prm,
                            const std::filesystem::path    &file,
                            const std::vector<std::string> &overrides)
  {
    parameter_file_directory() = fs::absolute(file).parent_path();
    const std::string     text = read_parameter_text(file, "parameter file");
    std::vector<fs::path> chain{fs::weakly_canonical(file)};
    int                   n_includes = 0;
    ExpandedText          expanded;
    expand_includes(file, text, false, chain, n_includes, expanded);
    record_entry_sources(expanded);
    try
      {
        std::istringstream in(expanded.text);
        prm.parse_input(in, file.string());
      }
    catch (const std::exception &e)
      {
        throw InputError(clean_exception_message(std::runtime_error(expanded.located(e.what(), file.string()))));
      }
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
           const std::string name   = joined(entry);
           const auto        origin = entry_source_files().find(name);
           // A value set in an included file is named with that file.
           const std::string where = (origin != entry_source_files().end() && !origin->second.empty() ?
                                        origin->second.string() :
                                        source) +
                                     ": " + name + " = '" + value_for_message(e.value) + "': ";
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
