// io: JSON, CSV tables and atomic files — the formats every scene writes.
#include <granular/io/atomic_file.h>
#include <granular/io/csv.h>
#include <granular/io/json.h>

#include "scratch_dir.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include <sys/wait.h>
#include <unistd.h>

using namespace granular::io;
namespace fs = std::filesystem;

using granular::testing::scratch_dir;

TEST_CASE("JSON round trip keeps numbers to full precision and order of members")
{
  Json j         = Json::object();
  j["pi"]        = M_PI;
  j["name"]      = "k_c \"quoted\"\n";
  j["flag"]      = true;
  j["series"]    = std::vector<double>{1e-300, -2.5, 3e300};
  j["nested"]["a"] = 1;
  const Json back = Json::parse(j.dump());
  CHECK(back.at("pi").as_number() == M_PI);
  CHECK(back.at("name").as_string() == "k_c \"quoted\"\n");
  CHECK(back.at("flag").as_bool());
  CHECK(back.at("series")[0].as_number() == 1e-300);
  CHECK(back.at("series")[2].as_number() == 3e300);
  CHECK(back.members().front().first == "pi");
  CHECK(back.at("nested").at("a").as_number() == 1);
}

TEST_CASE("Non-finite numbers are written as null so the file stays valid JSON")
{
  Json j     = Json::object();
  j["nan"]   = std::nan("");
  j["inf"]   = HUGE_VAL;
  const Json back = Json::parse(j.dump());
  CHECK(back.at("nan").type() == Json::Type::null);
  CHECK(back.at("inf").type() == Json::Type::null);
}

TEST_CASE("Malformed JSON is rejected with the offset")
{
  CHECK_THROWS_WITH(Json::parse("{\"a\": 1,,}"), Catch::Contains("offset"));
}

TEST_CASE("CSV round trip is exact")
{
  const auto dir = scratch_dir("csv");
  Table      t({"k_per_mm", "n_per_s"});
  t.add_row({0.015, 12.490370602180384});
  t.add_row({1e-7, 1.0 / 3.0});
  t.write_csv(dir / "t.csv");
  const Table r = Table::read_csv(dir / "t.csv");
  CHECK(r.n_rows() == 2);
  CHECK(r.column("n_per_s")[0] == 12.490370602180384);
  CHECK(r.column("n_per_s")[1] == 1.0 / 3.0);
  CHECK_THROWS(t.add_row({1.0}));
}

TEST_CASE("An interrupted atomic write leaves the old file and no temporary")
{
  const auto dir = scratch_dir("atomic");
  write_file_atomically(dir / "summary.json", "old");
  try
    {
      AtomicFile f(dir / "summary.json");
      f.stream() << "half-written";
      throw std::runtime_error("simulated crash before commit");
    }
  catch (const std::runtime_error &)
    {}
  std::ifstream in(dir / "summary.json");
  std::string   content;
  in >> content;
  CHECK(content == "old");
  int n_files = 0;
  for (const auto &e : fs::directory_iterator(dir))
    (void)e, ++n_files;
  CHECK(n_files == 1);
}

TEST_CASE("A resume removes the temporaries of dead writers only")
{
  const auto dir = scratch_dir("stale");
  // A pid that ran and is gone: a child that exits at once.
  const pid_t dead = ::fork();
  if (dead == 0)
    ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const auto touch = [&](const std::string &name) { std::ofstream(dir / name) << "x"; };
  touch(".interface.csv.tmp." + std::to_string(dead)); // a writer killed by -9
  touch(".summary.json.tmp." + std::to_string(::getpid())); // this process: alive
  touch("interface.csv");                                // committed
  touch("notes.tmp.txt");                                // not our pattern
  CHECK(remove_stale_temporaries(dir) == 1);
  CHECK_FALSE(fs::exists(dir / (".interface.csv.tmp." + std::to_string(dead))));
  CHECK(fs::exists(dir / (".summary.json.tmp." + std::to_string(::getpid()))));
  CHECK(fs::exists(dir / "interface.csv"));
  CHECK(fs::exists(dir / "notes.tmp.txt"));
}
