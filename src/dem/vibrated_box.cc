#include <granular/core/errors.h>
#include <granular/dem/bed.h>
#include <granular/dem/vibrated_box.h>
#include <granular/dem/wall.h>

#include <cmath>
#include <string>

namespace granular::dem
{
  double SideVibration::peak_acceleration(double g) const
  {
    const double omega = 2.0 * M_PI * frequency;
    return amplitude * omega * omega / g;
  }

  double SideVibration::frequency_for(double amplitude, double gamma, double g)
  {
    return std::sqrt(gamma * g / amplitude) / (2.0 * M_PI);
  }

  std::vector<std::size_t> add_side_vibrated_box(DemSystem &system, const Vector3 &lo, const Vector3 &hi,
                                                 const SideVibration &vibration, int species)
  {
    if (!(vibration.amplitude > 0.0) || !(vibration.frequency > 0.0))
      throw InputError("DEM vibrated box: amplitude and frequency must be > 0");
    const Domain &box = system.domain();
    for (int a = 0; a < 2; ++a)
      if (box.periodic[a] || !(lo[a] - vibration.amplitude > box.lo[a]) || !(hi[a] + vibration.amplitude < box.hi[a]))
        throw InputError(std::string("DEM vibrated box: the domain must hold the side walls' excursion along ") +
                         "xy"[a] + " (a non-periodic axis, walls +- amplitude inside)");
    std::vector<std::size_t> walls{system.add_wall(box_face_wall(2, -1, lo, hi, species))};
    for (int a = 0; a < 2; ++a)
      for (const int side : {-1, 1})
        {
          PlaneWall w = box_face_wall(a, side, lo, hi, species);
          w.motion    = PlaneWall::Motion::vibrated;
          // x walls move inwards together for sin > 0, y walls outwards.
          w.direction = a == 0 ? w.normal : Vector3(-w.normal);
          w.amplitude = vibration.amplitude;
          w.frequency = vibration.frequency;
          walls.push_back(system.add_wall(w));
        }
    return walls;
  }

  AxisBox wall_bounds(const DemSystem &system, double t, const Vector3 &lo, const Vector3 &hi)
  {
    AxisBox b{lo, hi};
    const Vector3 offset = system.wall_motion().offset(t);
    for (const PlaneWall &w : system.walls())
      for (int a = 0; a < 3; ++a)
        if (std::abs(std::abs(w.normal[a]) - 1.0) < 1e-12)
          {
            const double at = (w.point + w.displacement(t) + offset)[a];
            (w.normal[a] > 0 ? b.lo : b.hi)[a] = at;
          }
    return b;
  }

  BedDisplacement::BedDisplacement(const ParticleSet &p, std::size_t excluded, const Vector3 &lo, const Vector3 &hi,
                                   double margin)
  {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (i != excluded && p.moving(i))
        {
          const Vector3 &x = p.x[i];
          index.push_back(i), reference.push_back(x);
          in_centre.push_back(x.x() > lo.x() + margin && x.x() < hi.x() - margin && x.y() > lo.y() + margin &&
                              x.y() < hi.y() - margin);
        }
  }

  BedDisplacement::Sample BedDisplacement::measure(const ParticleSet &p) const
  {
    Sample s;
    for (std::size_t k = 0; k < index.size(); ++k)
      {
        const Vector3 dx = p.x[index[k]] - reference[k];
        const double  h = dx.x() * dx.x() + dx.y() * dx.y(), v = dx.z() * dx.z();
        for (Region *r : {&s.all, in_centre[k] ? &s.centre : &s.wall})
          r->horizontal += h, r->vertical += v, r->rise += dx.z(), ++r->count;
      }
    for (Region *r : {&s.all, &s.centre, &s.wall})
      if (r->count > 0)
        r->horizontal /= double(r->count), r->vertical /= double(r->count), r->rise /= double(r->count);
    return s;
  }
} // namespace granular::dem
