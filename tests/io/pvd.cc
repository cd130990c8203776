// io: the one .pvd writer (io/pvd.h) — frames by physical time, read back
// exactly, rewritten atomically.
#include <granular/io/pvd.h>

#include "scratch_dir.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

using namespace granular::io;
namespace fs = std::filesystem;

using granular::testing::scratch_dir;

TEST_CASE("PVD: frames go out by physical time and come back bit for bit", "[io][pvd]")
{
  const fs::path dir = scratch_dir("pvd-roundtrip");
  // Times a time stepper produces: not short decimals.
  const std::vector<PvdFrame> frames{{0.0, "f_0000.pvtu"}, {0.1 + 0.2, "f_0001.pvtu"}, {2.7795000000000001, "f_0002.pvtu"}};
  write_pvd(dir / "f.pvd", frames);
  const std::vector<PvdFrame> back = read_pvd(dir / "f.pvd");
  REQUIRE(back.size() == frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k)
    {
      CHECK(back[k].time == frames[k].time); // 17 digits: the same double
      CHECK(back[k].file == frames[k].file);
    }
  // Nothing left under a temporary name; no file means no frames.
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
  CHECK(read_pvd(dir / "missing.pvd").empty());
}

TEST_CASE("PVD: a collection rewrites the file after every frame and continues a series", "[io][pvd]")
{
  const fs::path dir = scratch_dir("pvd-collection");
  {
    PvdCollection pvd(dir / "p.pvd");
    pvd.add(0.0, "snapshots/p_0.vtu");
    pvd.add(0.5, "snapshots/p_1.vtu");
    CHECK(read_pvd(dir / "p.pvd").size() == 2);
  }
  // A resumed run starts from what the file lists.
  PvdCollection resumed(dir / "p.pvd", read_pvd(dir / "p.pvd"));
  resumed.add(1.0, "snapshots/p_2.vtu");
  const std::vector<PvdFrame> all = read_pvd(dir / "p.pvd");
  REQUIRE(all.size() == 3);
  CHECK(all[2].time == 1.0);
  CHECK(all[1].file == "snapshots/p_1.vtu");
  std::ifstream      in(dir / "p.pvd");
  std::ostringstream text;
  text << in.rdbuf();
  CHECK(text.str().find("<VTKFile type=\"Collection\"") != std::string::npos);
  CHECK(text.str().find("timestep=\"0.5\"") != std::string::npos);
}

TEST_CASE("PVD: a resume drops the frames written after its checkpoint; the text form is exact", "[io][pvd]")
{
  const fs::path dir = scratch_dir("pvd-resume");
  {
    PvdCollection pvd(dir / "p.pvd");
    for (int i = 0; i < 4; ++i)
      pvd.add(0.1 * i, "p_" + std::to_string(i) + ".vtu");
  }
  // A killed run wrote 4 frames, its checkpoint knew 2: the resume lists 2
  // and the frame it writes next is the third.
  PvdCollection resumed = PvdCollection::resume(dir / "p.pvd", 2);
  CHECK(resumed.size() == 2);
  resumed.add(0.2, "p_2.vtu");
  REQUIRE(read_pvd(dir / "p.pvd").size() == 3);
  CHECK(read_pvd(dir / "p.pvd")[2].file == "p_2.vtu");
  // set() replaces a cycle and drops the later ones (a study's cycles).
  resumed.set(1, 7.0, "q.vtu");
  REQUIRE(read_pvd(dir / "p.pvd").size() == 2);
  CHECK(read_pvd(dir / "p.pvd")[1].time == 7.0);
  // More frames asked for than the file has: all of them, no padding.
  CHECK(PvdCollection::resume(dir / "p.pvd", 10).size() == 2);
  CHECK(PvdCollection::resume(dir / "absent.pvd", 3).size() == 0);
  // to_text/from_text keep every bit of the times (0.1 has no short decimal).
  const std::vector<PvdFrame> back = PvdCollection::from_text(PvdCollection(dir / "x.pvd", {{0.1, "a.vtu"}, {1.0 / 3, "b.vtu"}}).to_text());
  REQUIRE(back.size() == 2);
  CHECK(back[0].time == 0.1);
  CHECK(back[1].time == 1.0 / 3);
  CHECK(back[1].file == "b.vtu");
  // An empty path keeps the list and writes nothing.
  PvdCollection quiet{fs::path()};
  quiet.add(1.0, "c.vtu");
  CHECK(quiet.size() == 1);
}
