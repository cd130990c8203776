#ifndef granular_core_scene_h
#define granular_core_scene_h

/**
 * @file
 * A scene is one runnable case (`set Scene = NAME` in a parameter file):
 * it declares the parameters it needs, reads them back, and runs, building
 * only the modules it uses. Scenes are listed in one explicit table, owned
 * by the scenes module (scenes/scene_table.h, src/scenes/scene_table.cc:
 * one row per scene: name, description, factory).
 */

namespace dealii
{
  class ParameterHandler;
}

namespace granular
{
  class RunContext;

  class Scene
  {
  public:
    virtual ~Scene() = default;

    /// Declare every parameter of this scene, each with default, pattern
    /// (the allowed range), unit and documentation.
    virtual void declare_parameters(dealii::ParameterHandler &prm) const = 0;

    /// Read the parameters back. Throw InputError (naming the entry and the
    /// allowed values) for combinations that the patterns cannot express.
    /// Called before anything is written.
    virtual void parse_parameters(dealii::ParameterHandler &prm) = 0;

    /// Do the work and write into ctx.output_dir().
    virtual void run(RunContext &ctx) = 0;
  };
} // namespace granular

#endif
