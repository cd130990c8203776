#ifndef granular_scenes_scene_table_h
#define granular_scenes_scene_table_h

/**
 * @file
 * The explicit table of scenes (src/scenes/scene_table.cc: one row per
 * scene) and the look-up by name. Owned by the scenes module: core defines
 * what a scene is (core/scene.h), not which scenes exist.
 */

#include <granular/core/scene.h>

#include <memory>
#include <string>
#include <vector>

namespace granular
{
  /// One row of the scene table.
  struct SceneInfo
  {
    std::string                      name;
    std::string                      description;
    std::unique_ptr<Scene> (*create)();
  };

  /// All scenes, in the order `granular --list-scenes` prints them.
  const std::vector<SceneInfo> &scene_table();

  /// The row for `name`; throws InputError listing the valid names.
  const SceneInfo &find_scene(const std::string &name);
} // namespace granular

#endif
