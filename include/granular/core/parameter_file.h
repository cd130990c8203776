#ifndef granular_core_parameter_file_h
#define granular_core_parameter_file_h

/**
 * @file
 * Reading a parameter file the way the `granular` executable does:
 * find the scene (`set Scene = NAME` at top level), declare the global
 * entries plus that scene's, parse the file (deal.II ParameterHandler; its
 * `include` lines resolved here, each from its own file's directory), apply
 * command-line overrides "Section/Entry=value".
 * Every failure is an InputError naming the file, line or entry and the
 * allowed values, with deal.II's exception boilerplate stripped.
 */

#include <deal.II/base/parameter_handler.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace granular
{
  /// Largest parameter file (or included file) read, in bytes.
  constexpr std::uintmax_t max_parameter_file_bytes = std::uintmax_t(4) << 20;
  /// Most `include` statements followed in one parse (all files together).
  constexpr int max_includes = 1000;
  /// Largest text of a parameter file with its included files put in place
  /// of their include lines, in bytes (a file may be included more than once).
  constexpr std::uintmax_t max_expanded_parameter_bytes = std::uintmax_t(64) << 20;
  /// Longest number accepted in a value, in characters (a double holds 17
  /// significant digits; longer ones are refused as bad input).
  constexpr std::size_t max_number_characters = 100;

  /// `value` as a message shows it: whole if short, else its first `keep`
  /// characters and "… (N characters)". Every message that quotes a value
  /// the user gave goes through it, so a refused value of megabytes is not
  /// printed back.
  std::string value_for_message(const std::string &value, std::size_t keep = 40);
  /// `message` with every word (text between spaces) of more than 400
  /// characters, longer than any path, cut by value_for_message(): for
  /// messages that quote a value whole (deal.II's, a scene's), before they
  /// are printed.
  std::string long_values_cut(const std::string &message);

  /// One command-line override "Section/Sub/Entry=value", split and trimmed.
  struct Assignment
  {
    std::vector<std::string> sections;
    std::string              entry, value;
  };

  /// Splits an override. Throws InputError naming it if it has no '=', no
  /// entry name before the '=', or an empty section name.
  Assignment parse_assignment(const std::string &assignment);

  /// Entries every scene has: "Scene", "Output directory".
  void declare_global_parameters(dealii::ParameterHandler &prm);

  /// The value of the top-level `set Scene = ...` line of `file`, or of the
  /// last override "Scene=..." if one is given. Throws InputError if absent,
  /// if two top-level lines name different scenes, or if `file` is no
  /// readable regular file of at most max_parameter_file_bytes.
  std::string find_scene_name(const std::filesystem::path   &file,
                              const std::vector<std::string> &overrides);

  /// Parses `file` into `prm` (declared already), then applies `overrides`.
  /// A relative `include` is taken from the directory of the file that
  /// holds the include line, at every depth (as the C preprocessor does);
  /// the working directory plays no part, and is not changed. The includes
  /// are put in place of their lines before deal.II reads the text, and
  /// `file` and every file it includes must be readable regular files (no
  /// directory, device or pipe) of at most max_parameter_file_bytes, no
  /// file may include itself, directly or through others, an included file
  /// must close the subsections it opens (and only those), and the whole
  /// text may hold at most max_includes includes and
  /// max_expanded_parameter_bytes. The values read are then checked with
  /// check_parameter_values(). Every failure is an InputError naming the
  /// file (and line) or the override; a line of an included file is named
  /// as that file's line, not as a line of `file`.
  void parse_parameter_file(dealii::ParameterHandler       &prm,
                            const std::filesystem::path    &file,
                            const std::vector<std::string> &overrides);

  /// The file an entry ("Section/Entry") names (a mesh, a data table): a
  /// relative path is taken from the directory of the file whose `set` line
  /// gave the value in the parameter file parsed last (an included file's
  /// own directory), or of that top-level file for a value from --set or a
  /// default, then from the working directory. Throws InputError naming
  /// `entry` if neither exists.
  std::filesystem::path input_file_path(const std::string &value, const std::string &entry);

  /// Applies one "Section/Sub/Entry=value" override; throws InputError for
  /// unknown entries and values outside the entry's pattern.
  void apply_override(dealii::ParameterHandler &prm, const std::string &assignment);

  /// Checks what deal.II's patterns let through but its conversions refuse:
  /// a number of more than max_number_characters characters; a number whose
  /// magnitude is below the smallest normal double (e.g.
  /// 1e-310, which Patterns::Double accepts and get_double() cannot
  /// convert) or beyond the largest, in an entry of Double pattern or a
  /// value made of numbers only; and a value with '{' (deal.II skips the
  /// pattern check for those). Throws InputError naming the included file
  /// that set the value, else `source` (the file or the override), the
  /// entry and its allowed values.
  void check_parameter_values(const dealii::ParameterHandler &prm, const std::string &source);

  /// The human part of a deal.II exception message ("Additional information"),
  /// the values it quotes cut by long_values_cut().
  std::string clean_exception_message(const std::exception &e);

  /// The parameter values in use, as a compact JSON text (deal.II ShortJSON).
  std::string parameters_as_json(const dealii::ParameterHandler &prm);

  /// The parameter reference of a scene as Markdown (name, default, allowed
  /// values, documentation), generated from the declarations.
  std::string parameters_as_markdown(const dealii::ParameterHandler &prm,
                                     const std::string              &scene_name,
                                     const std::string              &scene_description);
  /// Every parameter as a parameter-file listing: documentation (with
  /// unit), allowed values and default of each entry.
  std::string parameters_as_listing(const dealii::ParameterHandler &prm);
} // namespace granular

#endif
