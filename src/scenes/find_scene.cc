#include <granular/core/errors.h>
#include <granular/scenes/scene_table.h>

namespace granular
{
  const SceneInfo &find_scene(const std::string &name)
  {
    std::string valid;
    for (const auto &row : scene_table())
      {
        if (row.name == name)
          return row;
        valid += (valid.empty() ? "" : ", ") + row.name;
      }
    throw InputError("unknown scene '" + name + "'; valid scenes: " + valid);
  }
} // namespace granular
