// The .pvd collection writer and reader (pvd.h).
#include <granular/io/atomic_file.h>
#include <granular/io/pvd.h>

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

  void PvdCollection::add(double time, const std::string &frame_file)
  {
    list.push_back({time, frame_file});
    write_pvd(file, list);
  }
} // namespace granular::io
