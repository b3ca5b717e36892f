// Every file tillsim reads is opened by one rule (core::InputFile): a regular file, or a clear
// error with the system's reason. A FIFO with no writer once blocked the scenario, the boundary
// file, the noise data, a sweep's base and a part's meta for ever; each command runs under
// `timeout` so that a return of that bug fails the test (exit 124) instead of hanging the suite.
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cli_helpers.hpp"
#include "tillsim/field/boundary_file.hpp"

namespace {

using namespace tillsim_test;

/// A folder of the test's own holding a FIFO `fifo` that nothing ever writes.
fs::path with_fifo(const std::string& test) {
  const fs::path d = scratch() / test;
  fs::create_directories(d);
  if (!fs::exists(d / "fifo")) EXPECT_EQ(::mkfifo((d / "fifo").c_str(), 0600), 0);
  return d;
}

Result bounded(const std::string& args) { return tillsim_test::shell("timeout 60 " + std::string(TILLSIM_EXE) + " " + args + " 2>&1"); }

const std::string kFifo = "is a FIFO (named pipe), not a regular file";

TEST(InputFiles, AFifoAsTheScenarioIsRefusedAtOnce) {
  const fs::path d = with_fifo("scenario");
  const auto r = bounded("validate " + (d / "fifo").string());
  EXPECT_EQ(r.rc, 3) << r.out;
  EXPECT_EQ(r.out, (d / "fifo").string() + ": cannot open: " + kFifo + "\n");
}

TEST(InputFiles, AFifoAsNoiseDataIsALocatedError) {
  const fs::path d = with_fifo("noise");
  std::ofstream(d / "s.yaml") << "schema_version: 1\nfield: {width_m: 50, length_m: 200}\n"
                                 "time_model:\n  stochastic: {replications: 10, data: fifo}\n";
  const auto r = bounded("validate " + (d / "s.yaml").string());
  EXPECT_EQ(r.rc, 3) << r.out;
  EXPECT_NE(r.out.find("s.yaml:4:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("time_model.stochastic.data: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("fifo: cannot open: " + kFifo), std::string::npos) << r.out;
}

TEST(InputFiles, AFifoAsASweepsBaseScenarioIsLocatedAtItsKey) {
  // The sweep reader asked the system why the base could not be read by opening it again: that
  // second open blocked on the FIFO.
  const fs::path d = with_fifo("sweep");
  std::ofstream(d / "w.yaml") << "schema_version: 1\nscenario: fifo\naxes: {field.headland_m: [6, 8]}\n";
  const auto r = bounded("sweep " + (d / "w.yaml").string() + " --out " + (d / "o.csv").string());
  EXPECT_EQ(r.rc, 3) << r.out;
  EXPECT_NE(r.out.find("w.yaml:2:11: scenario: " + (d / "fifo").string() + ": cannot open: " + kFifo), std::string::npos) << r.out;
}

TEST(InputFiles, AFifoAsAPartsMetaIsRefused) {
  const fs::path d = with_fifo("merge");
  std::ofstream(d / "p.csv") << "x\n";
  fs::create_symlink(d / "fifo", d / "p.csv.meta.json");
  const auto r = bounded("merge " + (d / "p.csv").string() + " --out " + (d / "m.csv").string());
  EXPECT_EQ(r.rc, 3) << r.out;
  EXPECT_NE(r.out.find("p.csv.meta.json: cannot open: " + kFifo), std::string::npos) << r.out;
}

TEST(InputFiles, AFifoAsADataFileOfAnyCommandIsRefused) {
  const fs::path d = with_fifo("data");
  const std::string f = (d / "fifo").string();
  for (const std::string& args : {"calibrate --data " + f, "table1 --printed " + f, "sieve-fit " + f, "plot " + f + " --x a --y b --out " +
                                      (d / "p.svg").string()}) {
    const auto r = bounded(args);
    EXPECT_EQ(r.rc, 3) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(f + ": cannot open: " + kFifo), std::string::npos) << args << "\n" << r.out;
  }
}

TEST(InputFiles, AFifoAsABoundaryFileOrBesideOneIsALocatedError) {
  if (!tillsim::field::reads_boundary_files()) GTEST_SKIP() << "built without GDAL";
  const fs::path d = with_fifo("boundary");
  const auto scenario = [&](const std::string& file) {
    std::ofstream(d / "s.yaml") << "schema_version: 1\nfield: {headland_m: 7, boundary_file: " + file + "}\n";
    return (d / "s.yaml").string();
  };
  auto r = bounded("validate " + scenario("fifo"));
  EXPECT_EQ(r.rc, 3) << r.out;
  EXPECT_EQ(r.out, (d / "s.yaml").string() + ":2:24: field.boundary_file: " + (d / "fifo").string() + ": cannot open: " + kFifo + "\n");
  // GDAL's CSV driver reads b.csvt beside b.csv for the columns' types: a FIFO there blocked GDAL.
  std::ofstream(d / "b.csv") << "id,WKT\n1,\"POLYGON ((0 0, 50 0, 50 200, 0 200, 0 0))\"\n";
  fs::create_symlink(d / "fifo", d / "b.csvt");
  r = bounded("validate " + scenario("b.csv"));
  EXPECT_EQ(r.rc, 3) << r.out;
  EXPECT_NE(r.out.find("field.boundary_file: " + (d / "b.csvt").string() + ": cannot open: " + kFifo), std::string::npos) << r.out;
  fs::remove(d / "b.csvt");
  r = bounded("validate " + scenario("b.csv"));
  EXPECT_EQ(r.rc, 0) << r.out;
}

}  // namespace
