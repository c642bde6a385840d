// SPDX-License-Identifier: MIT
// The CSV writer and validating loader: every rejection names file, line and column; a
// written file reads back bit for bit.
#include <srl/host/csv.hpp>
#include <srl/host/dataset.hpp>

#include <catch2/catch.hpp>

#include "temp_files.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include <unistd.h>

using namespace srl::host;
namespace fs = std::filesystem;

namespace {

const fs::path& temp_dir() { return srl_test::temp_dir("srl_test_loader"); }

std::string write_file(const std::string& name, const std::string& text) {
    return srl_test::write_text(temp_dir() / name, text);
}

// Loads `text` from a file called `name` and checks it is rejected at (line, column) with a
// message naming the file, the line and the column and containing `what`.
void check_rejected(const std::string& name, const std::string& text, std::size_t line, std::size_t column,
                    const std::string& what, const LoadOptions& options = {}) {
    const std::string path = write_file(name, text);
    const LoadResult r = load_csv(path, options);
    REQUIRE_FALSE(r.ok());
    REQUIRE(r.error.has_value());
    const std::string msg = r.error->message();
    CAPTURE(msg);
    CHECK(r.error->file == path);
    CHECK(r.error->line == line);
    CHECK(r.error->column == column);
    CHECK_THAT(msg, Catch::StartsWith(path));
    CHECK_THAT(msg, Catch::Contains("line " + std::to_string(line) + ","));
    CHECK_THAT(msg, Catch::Contains("column " + std::to_string(column)));
    CHECK_THAT(msg, Catch::Contains(what));
}

const std::string h33 = "x,y,z,t1,t2,t3\n";  // PUMA 3x3

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("loader: a valid file, with the arm and shape inferred from the header", "[loader]") {
    const std::string path = write_file("ok.csv", "x,y,z,roll,pitch,yaw,t1,t2,d3\n"
                                                  "0,0.25,1,0.5,0.5,0.5,0.125,1e-3,0.75\r\n"
                                                  " 0.5 ,\t0.5,0.5,0.5,0.5,0.5,0.5,0.5,0.5");  // no final newline
    const LoadResult r = load_csv(path);
    REQUIRE(r.ok());
    CHECK(r.dataset.arm() == Arm::stanford);
    CHECK(r.dataset.shape() == Shape::s6x3);
    REQUIRE(r.dataset.rows() == 2);
    CHECK(r.dataset.input(0, 1) == 0.25);
    CHECK(r.dataset.input(0, 2) == 1.0);
    CHECK(r.dataset.target(0, 1) == 0.001);
    CHECK(r.dataset.target(0, 2) == 0.75);
    CHECK(r.dataset.input(1, 0) == 0.5);

    for (Arm arm : all_arms) {
        for (Shape shape : all_shapes) {
            const std::size_t n = input_count(shape) + target_count(shape);
            std::string text = csv_header(arm, shape) + "\n";
            for (std::size_t c = 0; c < n; ++c) text += c == 0 ? "0.5" : ",0.5";
            const LoadResult one = parse_csv(text + "\n", "buffer");
            REQUIRE(one.ok());
            CHECK(one.dataset.arm() == arm);
            CHECK(one.dataset.shape() == shape);
            CHECK(one.dataset.rows() == 1);
        }
    }
}

TEST_CASE("loader: write then load reproduces every double bit-exactly", "[loader]") {
    for (Arm arm : all_arms) {
        for (Shape shape : all_shapes) {
            const Dataset d = generate(arm, shape, 2000, 77, 5);
            const std::string path =
                (temp_dir() / ("rt-" + std::string(to_string(arm)) + std::string(to_string(shape)) + ".csv")).string();
            std::string error;
            REQUIRE(write_csv_file(path, d, &error));
            CHECK(error.empty());
            const LoadResult r = load_csv(path, LoadOptions{arm, shape});
            REQUIRE(r.ok());
            REQUIRE(r.dataset.rows() == d.rows());
            CHECK(r.dataset.arm() == arm);
            CHECK(r.dataset.shape() == shape);
            std::size_t differing = 0;
            for (std::size_t i = 0; i < d.values().size(); ++i) differing += !same_bits(d.values()[i], r.dataset.values()[i]);
            CHECK(differing == 0);
        }
    }
    // Awkward values: the smallest subnormal, the largest double below 1, 1/3, 0.1, -0.
    Dataset d(Arm::puma, Shape::s3x3, 2);
    const double special[] = {std::numeric_limits<double>::denorm_min(), std::nextafter(1.0, 0.0), 1.0 / 3.0, 0.1,
                              -0.0, 1.0, 0.0, std::numeric_limits<double>::min(), 2.5e-300, 0.9999999999999999,
                              1e-17, 0.123456789012345678};
    std::copy(std::begin(special), std::end(special), d.data());
    const LoadResult r = parse_csv(to_csv(d));
    REQUIRE(r.ok());
    for (std::size_t i = 0; i < 12; ++i) {
        CAPTURE(i);
        CHECK(same_bits(r.dataset.values()[i], special[i]));
    }
}

TEST_CASE("loader: an atomic write leaves no temporary file and replaces an old one", "[loader]") {
    const fs::path dir = temp_dir() / "atomic";
    fs::create_directories(dir);
    const std::string path = (dir / "a.csv").string();
    REQUIRE(write_csv_file(path, generate(Arm::puma, Shape::s3x3, 10, 1, 0)));
    REQUIRE(write_csv_file(path, generate(Arm::puma, Shape::s3x3, 20, 1, 0)));
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        ++files;
        CHECK(e.path().filename() == "a.csv");
    }
    CHECK(files == 1);
    CHECK(load_csv(path).dataset.rows() == 20);

    // An impossible directory (a path below a regular file).
    const std::string blocker = write_file("plain-file", "x");
    std::string error;
    CHECK_FALSE(write_csv_file(blocker + "/sub/b.csv", generate(Arm::puma, Shape::s3x3, 3, 1, 0), &error));
    CHECK_THAT(error, Catch::Contains(blocker));
}

TEST_CASE("loader rejects an empty file", "[loader]") {
    check_rejected("empty.csv", "", 1, 1, "empty");
    check_rejected("blank.csv", "\n  \r\n\n", 1, 1, "empty");
}

TEST_CASE("loader rejects a missing header", "[loader]") {
    check_rejected("noheader.csv", "0.5,0.5,0.5,0.1,0.2,0.3\n0.5,0.5,0.5,0.1,0.2,0.3\n", 1, 1, "missing header");
}

TEST_CASE("loader rejects an unknown or mismatched header", "[loader]") {
    check_rejected("unknown.csv", "x,y,q,t1,t2,t3\n0,0,0,0,0,0\n", 1, 3, "unknown column name 'q'");
    check_rejected("short.csv", "x,y,z,t1,t2\n0,0,0,0,0\n", 1, 6, "header ends after 5 columns");
    check_rejected("long.csv", "x,y,z,t1,t2,t3,t4\n0,0,0,0,0,0,0\n", 1, 7, "extra column 't4'");
    check_rejected("order.csv", "x,y,z,t2,t1,t3\n0,0,0,0,0,0\n", 1, 4, "'t1' was expected");
    check_rejected("mixed.csv", "x,y,z,roll,pitch,yaw,t1,t2,d3,t4,t5,t6,t6\n", 1, 13, "extra column");
    check_rejected("case.csv", "X,y,z,t1,t2,t3\n0,0,0,0,0,0\n", 1, 1, "unknown column name 'X'");
    check_rejected("emptyname.csv", "x,,z,t1,t2,t3\n0,0,0,0,0,0\n", 1, 2, "unknown column name ''");
}

TEST_CASE("loader rejects a header other than the expected arm or shape", "[loader]") {
    check_rejected("arm.csv", h33 + "0,0,0,0,0,0\n", 1, 6, "puma 3x3", LoadOptions{Arm::stanford, std::nullopt});
    check_rejected("shape.csv", h33 + "0,0,0,0,0,0\n", 1, 4, "but the puma 6x3 header is",
                   LoadOptions{std::nullopt, Shape::s6x3});
}

TEST_CASE("loader rejects a wrong column count", "[loader]") {
    check_rejected("few.csv", h33 + "0,0,0,0,0,0\n0.5,0.5,0.5,0.5,0.5\n", 3, 6, "has 5 columns");
    check_rejected("many.csv", h33 + "0,0,0,0,0,0,0\n", 2, 7, "has 7 columns");
    check_rejected("emptyline.csv", h33 + "0,0,0,0,0,0\n\n0,0,0,0,0,0\n", 3, 1, "empty line");
}

TEST_CASE("loader rejects non-numeric fields", "[loader]") {
    check_rejected("word.csv", h33 + "0.5,abc,0.5,0.5,0.5,0.5\n", 2, 2, "'abc' is not a number");
    check_rejected("suffix.csv", h33 + "0.5,0.5,0.5x,0.5,0.5,0.5\n", 2, 3, "'0.5x' is not a number");
    check_rejected("twodots.csv", h33 + "0.5,0.5,0.5,0.5,0.5,0.5\n0.5,0.5,0.5,0.5,0..5,0.5\n", 3, 5, "not a number");
    check_rejected("plus.csv", h33 + "+0.5,0.5,0.5,0.5,0.5,0.5\n", 2, 1, "not a number");
    check_rejected("emptyfield.csv", h33 + "0.5,0.5,,0.5,0.5,0.5\n", 2, 3, "empty field");
    check_rejected("huge.csv", h33 + "0.5,0.5,0.5,0.5,0.5,1e999\n", 2, 6, "out of the range");
}

TEST_CASE("loader rejects NaN and infinities", "[loader]") {
    check_rejected("nan.csv", h33 + "0.5,0.5,nan,0.5,0.5,0.5\n", 2, 3, "not a finite number");
    check_rejected("inf.csv", h33 + "0.5,0.5,0.5,inf,0.5,0.5\n", 2, 4, "not a finite number");
    check_rejected("minf.csv", h33 + "0.5,0.5,0.5,0.5,-infinity,0.5\n", 2, 5, "not a finite number");
}

TEST_CASE("loader rejects values outside [0, 1]", "[loader]") {
    check_rejected("above.csv", h33 + "0.5,1.5,0.5,0.5,0.5,0.5\n", 2, 2, "outside [0, 1]");
    check_rejected("below.csv", h33 + "0.5,0.5,0.5,0.5,0.5,-0.1\n", 2, 6, "outside [0, 1]");
    check_rejected("ulp.csv", h33 + "1.0000000000000002,0.5,0.5,0.5,0.5,0.5\n", 2, 1, "outside [0, 1]");
    // The message names the column too.
    const LoadResult r = parse_csv(h33 + "0.5,0.5,0.5,0.5,2,0.5\n", "mem");
    REQUIRE_FALSE(r.ok());
    CHECK(r.error->message() == "mem, line 2, column 5 (t2): value '2' is outside [0, 1]");
}

TEST_CASE("loader rejects a header without data rows", "[loader]") {
    check_rejected("headeronly.csv", h33, 2, 1, "no data rows");
}

TEST_CASE("loader reports a file it cannot read", "[loader]") {
    const std::string missing = (temp_dir() / "does-not-exist.csv").string();
    const LoadResult r = load_csv(missing);
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error->message(), Catch::StartsWith(missing) && Catch::Contains("cannot open"));
    const LoadResult d = load_csv(temp_dir().string());
    REQUIRE_FALSE(d.ok());
    CHECK_THAT(d.error->message(), Catch::Contains("directory"));
}
