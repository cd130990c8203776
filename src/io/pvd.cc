// The .pvd collection writer and reader (pvd.h).
#include <granular/io/atomic_file.h>
#include <granular/io/pvd.h>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>

namespace granular::io
{
  void write_pvd(const std::filesystem::path &pvd_file, const std::vector<PvdFrame> &frames)
  {
    std::ostringstream s;
    s << std::setprecision(17);
    s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
    for (const PvdFrame &f : frames)
      s << "    <DataSet timestep=\"" << f.time << "\" group=\"\" part=\"0\" file=\"" << f.file << "\"/>\n";
    s << "  </Collection>\n</VTKFile>\n";
    write_file_atomically(pvd_file, s.str());
  }

  std::vector<PvdFrame> read_pvd(const std::filesystem::path &pvd_file)
  {
    std::vector<PvdFrame> frames;
    std::ifstream         in(pvd_file);
    if (!in)
      return frames;
    const std::regex data_set("timestep=\"([^\"]*)\".*file=\"([^\"]*)\"");
    std::string      line;
    std::smatch      m;
    while (std::getline(in, line))
      if (std::regex_search(line, m, data_set))
        frames.push_back({std::strtod(m[1].str().c_str(), nullptr), m[2].str()});
    return frames;
  }

  PvdCollection::PvdCollection(std::filesystem::path pvd_file, std::vector<PvdFrame> frames)
    : file(std::move(pvd_file)), list(std::move(frames))
  {}

  PvdCollection PvdCollection::resume(std::filesystem::path pvd_file, std::size_t n_frames)
  {
    std::vector<PvdFrame> frames = read_pvd(pvd_file);
    frames.resize(std::min(frames.size(), n_frames));
    return PvdCollection(std::move(pvd_file), std::move(frames));
  }

  void PvdCollection::add(double time, const std::string &frame_file)
  {
    set(list.size(), time, frame_file);
  }

  void PvdCollection::set(std::size_t index, double time, const std::string &frame_file)
  {
    list.resize(std::min(list.size(), index));
    list.push_back({time, frame_file});
    if (!file.empty())
      write_pvd(file, list);
  }

  std::string PvdCollection::to_text() const
  {
    std::ostringstream s;
    s << std::hexfloat;
    for (const PvdFrame &f : list)
      s << f.time << " " << f.file << "\n";
    return s.str();
  }

  std::vector<PvdFrame> PvdCollection::from_text(const std::string &text)
  {
    std::vector<PvdFrame> frames;
    std::istringstream    in(text);
    std::string           t, name;
    while (in >> t >> name)
      frames.push_back({std::strtod(t.c_str(), nullptr), name});
    return frames;
  }
} // namespace granular::io
