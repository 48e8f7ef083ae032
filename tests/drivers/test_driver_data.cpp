// Driver data files: linear interpolation at and between sample times, held
// outside them; Chrono's driver files as they are; bad files refused naming
// file and line.
#include "support/chrono_data.h"
#include "support/temp_dir.h"
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "drivers/common/driver_data.h"

namespace motive::plugins::drivers {
namespace {

namespace fs = std::filesystem;

std::string write(const std::string& text) {
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "motive_driver_data";
  fs::create_directories(dir);
  std::ofstream(dir / "d.txt") << text;
  return (dir / "d.txt").string();
}

std::string error_of(const std::string& text) {
  try {
    read_driver_data(write(text), "d.txt");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(DriverData, InterpolatesLinearlyAndHoldsOutside) {
  const DriverData d = read_driver_data(write(" 0.0  0.0  0.0  0.0\n\n 0.5  0.0  0.5  0.0\n 3.0  0.0  0.5  0.0\n"
                                              " 5.0  0.5  0.4  0.0\n 9.0  0.0  0.0  1.0\n"),
                                        "d.txt");
  ASSERT_EQ(d.records.size(), 5u);
  // at the sample times: the samples
  for (const DriverRecord& r : d.records) {
    const DriverInputs u = d.at(r.time);
    EXPECT_DOUBLE_EQ(u.steering, r.inputs.steering);
    EXPECT_DOUBLE_EQ(u.throttle, r.inputs.throttle);
    EXPECT_DOUBLE_EQ(u.braking, r.inputs.braking);
  }
  EXPECT_DOUBLE_EQ(d.at(0.25).throttle, 0.25);
  EXPECT_DOUBLE_EQ(d.at(4.0).steering, 0.25);
  EXPECT_DOUBLE_EQ(d.at(4.0).throttle, 0.45);
  EXPECT_DOUBLE_EQ(d.at(8.0).braking, 0.75);
  EXPECT_DOUBLE_EQ(d.at(8.0).steering, 0.125);
  EXPECT_DOUBLE_EQ(d.at(-1).throttle, 0);
  EXPECT_DOUBLE_EQ(d.at(100).braking, 1);
  EXPECT_DOUBLE_EQ(d.at(100).clutch, 0);
}

TEST(DriverData, FifthColumnIsTheClutch) {
  const DriverData d = read_driver_data(write("0 0 0 0 1\n2 0 0.8 0 0\n"), "d.txt");
  EXPECT_DOUBLE_EQ(d.at(0.5).clutch, 0.75);
  EXPECT_DOUBLE_EQ(d.at(0.5).throttle, 0.2);
}

// Motive's sixth column: the gear is held from each line to the next, never
// interpolated; without the column the driver asks for no gear.
TEST(DriverData, SixthColumnIsTheGearHeldBetweenLines) {
  const DriverData d = read_driver_data(write("0 0 0.5 0 0 1\n2 0 0.5 0 1 2\n3 0 0.5 0 0 -1\n"), "d.txt");
  EXPECT_EQ(d.at(-1).gear, 1);
  EXPECT_EQ(d.at(1.99).gear, 1);
  EXPECT_EQ(d.at(2.0).gear, 2);
  EXPECT_EQ(d.at(2.5).gear, 2);
  EXPECT_DOUBLE_EQ(d.at(2.5).clutch, 0.5);  // the clutch still interpolates
  EXPECT_EQ(d.at(3.0).gear, -1);
  EXPECT_EQ(d.at(10).gear, -1);
  const DriverData four = read_driver_data(write("0 0 0 0\n1 0 1 0\n"), "d.txt");
  EXPECT_EQ(four.at(0.5).gear, DriverInputs::kKeepGear);
}

TEST(DriverData, ChronoDriverFilesAsTheyAre) {
  if (!fs::is_directory(motive_test::chrono_data_dir())) GTEST_SKIP() << "no Chrono vehicle data";
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(motive_test::chrono_data_dir())) {
    if (e.path().extension() != ".txt" || e.path().parent_path().filename() != "driver") continue;
    SCOPED_TRACE(e.path().string());
    const DriverData d = read_driver_data(e.path().string(), e.path().filename().string());
    EXPECT_GE(d.records.size(), 4u);
    ++n;
  }
  EXPECT_GE(n, 7);
  const DriverData s = read_driver_data(motive_test::chrono_data_dir().string() + "/generic/driver/Sample_Maneuver.txt", "s");
  EXPECT_DOUBLE_EQ(s.at(4.0).steering, 0.25);
}

TEST(DriverData, BadFilesRefusedNamingFileAndLine) {
  EXPECT_EQ(error_of("0 0 0 0\n1 0 0.5\n"),
            "d.txt:2: expected 4 to 6 numbers (time steering throttle braking [clutch [gear]]), got 3");
  EXPECT_EQ(error_of("0 0 0 0 0 1\n1 0 0 0 0 2.5\n"),
            "d.txt:2: gear 2.500000 is not a gear: expected an integer >= -1 (-1 reverse, 0 neutral)");
  EXPECT_EQ(error_of("0 0 0 0 0 -2\n"),
            "d.txt:1: gear -2.000000 is not a gear: expected an integer >= -1 (-1 reverse, 0 neutral)");
  EXPECT_EQ(error_of("0 0 0 0\n1 0 0.5 0\n1 0 0.6 0\n"),
            "d.txt:3: time 1.000000 s is not after the previous line's 1.000000 s (time must increase strictly)");
  EXPECT_EQ(error_of("0 0 0 0\n2 0 0 0\n\n1 0 0 0\n"),
            "d.txt:4: time 1.000000 s is not after the previous line's 2.000000 s (time must increase strictly)");
  EXPECT_EQ(error_of("0 0 0 0\n1 0 0 0 0\n"), "d.txt:2: expected 4 numbers as on line 1, got 5");
  EXPECT_EQ(error_of("0 0 0 0\n1 abc 0 0\n"), "d.txt:2: expected a number, got \"abc\"");
  EXPECT_EQ(error_of("0 1.5 0 0\n"), "d.txt:1: steering 1.500000 out of [-1, 1]");
  EXPECT_EQ(error_of("0 0 0 -0.1\n"), "d.txt:1: braking -0.100000 out of [0, 1]");
  EXPECT_NE(error_of("\n\n").find("d.txt:0: no records"), std::string::npos);
  EXPECT_NE(error_of("").find("no records"), std::string::npos);
  try {
    read_driver_data("/nonexistent/x.txt", "x.txt");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_STREQ(e.what(), "x.txt: cannot open the file");
  }
}

}  // namespace
}  // namespace motive::plugins::drivers
