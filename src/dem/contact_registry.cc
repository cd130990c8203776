// The registration table: one row per sub-model, keyword → factory.
// Adding a model = one class in contact_submodels_impl.h + one row here.
#include <granular/dem/contact_registry.h>
#include <granular/core/errors.h>

#include "contact_submodels_impl.h"

#include <functional>

namespace granular::dem
{
  namespace
  {
    template <class Base>
    struct Row
    {
      const char                             *keyword;
      std::function<std::unique_ptr<Base>()> create;
    };

    template <class T, class... Args>
    auto creator(Args... args)
    {
      return [=]() { return std::make_unique<T>(args...); };
    }

    const std::vector<Row<NormalModel>> normal_table = {
      {"hooke", creator<HookeNormal>()},
      {"hertz", creator<HertzNormalOf<false>>()},
      {"hertz/material", creator<HertzNormalOf<true>>()},
    };
    const std::vector<Row<DampingModel>> damping_table = {
      {"none", creator<NoDamping>()},
      {"linear", creator<LinearDamping>()},
      {"restitution", creator<RestitutionDamping>()},
      {"hertz/liggghts", creator<HertzLiggghtsDamping>()},
    };
    const std::vector<Row<TangentialModel>> tangential_table = {
      {"none", creator<NoTangential>()},
      {"linear_history", creator<LinearTangential>()},
      {"mindlin", creator<MindlinTangential>()},
    };
    const std::vector<Row<FrictionModel>> friction_table = {
      {"coulomb", creator<CoulombFriction>()},
    };

    template <class Base>
    std::vector<std::string> keywords_of(const std::vector<Row<Base>> &table)
    {
      std::vector<std::string> k;
      for (const auto &row : table)
        k.emplace_back(row.keyword);
      return k;
    }

    std::string joined(const std::vector<std::string> &k, const char *sep)
    {
      std::string s;
      for (std::size_t i = 0; i < k.size(); ++i)
        s += (i ? sep : "") + k[i];
      return s;
    }

    template <class Base>
    std::unique_ptr<Base> make(const std::vector<Row<Base>> &table, const std::string &keyword,
                               const char *family)
    {
      for (const auto &row : table)
        if (keyword == row.keyword)
          return row.create();
      throw InputError(std::string("DEM/") + family + " model: unknown keyword '" + keyword +
                       "'; allowed: " + joined(keywords_of(table), ", "));
    }
  } // namespace

  std::unique_ptr<NormalModel> make_normal_model(const std::string &k)
  {
    return make(normal_table, k, "Normal");
  }
  std::unique_ptr<DampingModel> make_damping_model(const std::string &k)
  {
    return make(damping_table, k, "Damping");
  }
  std::unique_ptr<TangentialModel> make_tangential_model(const std::string &k)
  {
    return make(tangential_table, k, "Tangential");
  }
  std::unique_ptr<FrictionModel> make_friction_model(const std::string &k)
  {
    return make(friction_table, k, "Friction");
  }

  std::vector<std::string> model_keywords(const std::string &family)
  {
    if (family == "normal")
      return keywords_of(normal_table);
    if (family == "damping")
      return keywords_of(damping_table);
    if (family == "tangential")
      return keywords_of(tangential_table);
    if (family == "friction")
      return keywords_of(friction_table);
    throw InputError("model_keywords: unknown family '" + family +
                     "'; allowed: normal, damping, tangential, friction");
  }

  std::string model_selection(const std::string &family)
  {
    return joined(model_keywords(family), "|");
  }
} // namespace granular::dem
