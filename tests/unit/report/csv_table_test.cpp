#include <gtest/gtest.h>

#include <cmath>
#include <sylva/core/error.hpp>
#include <sylva/report/csv_table.hpp>

#include "test_folder.hpp"

using namespace sylva;
using sylva::test::error_of;

TEST(CsvTable, ReadsNumbersAndTextColumns) {
  const sylva::test::TempFolder dir;
  const auto p = dir.write("brf.csv", "band,vza_deg,brf\r\nred,-15,0.031\nnir,+30,nan\n\n");
  const CsvTable t = read_csv_table(p, {"band"}, {"band", "brf"});
  ASSERT_EQ(t.cells.size(), 2u);
  EXPECT_EQ(t.columns, (std::vector<std::string>{"band", "vza_deg", "brf"}));
  EXPECT_EQ(t.cells[1][0], "nir");
  EXPECT_TRUE(std::isnan(t.numbers[0][0]));
  EXPECT_DOUBLE_EQ(t.numbers[0][1], -15);
  EXPECT_DOUBLE_EQ(t.numbers[1][1], 30);
  EXPECT_TRUE(std::isnan(t.numbers[1][2]));
  EXPECT_EQ(t.column("brf"), 2u);
  EXPECT_FALSE(t.has_column("stderr"));
}

TEST(CsvTable, QuotedCellsAreReadWhole) {
  const sylva::test::TempFolder dir;
  const auto p = dir.write("brf.csv", "soil,band,brf\n\"[0.1, 0.5]\",red,0.03\n\"say \"\"hi\"\", x\",nir,\"0.5\"\n");
  const CsvTable t = read_csv_table(p, {"soil", "band"}, {"brf"});
  ASSERT_EQ(t.cells.size(), 2u);
  EXPECT_EQ(t.cells[0][0], "[0.1, 0.5]");
  EXPECT_EQ(t.cells[1][0], "say \"hi\", x");
  EXPECT_DOUBLE_EQ(t.numbers[1][2], 0.5);
  EXPECT_EQ(t.lines, (std::vector<int>{2, 3}));
}

TEST(CsvTable, BadTablesNameTheFileLineAndCell) {
  const sylva::test::TempFolder dir;
  const auto read = [&](const std::string& text) {
    const auto p = dir.write("t.csv", text);
    return error_of([&] { read_csv_table(p, {"band"}, {"band", "brf"}); });
  };
  const std::string f = (dir.path() / "t.csv").string();
  EXPECT_EQ(read(""), f + ":1: empty, expected a header row");
  EXPECT_EQ(read("band,brf\nred,0.1\nred,x1\n"), f + ":3: column 'brf' = 'x1' is not a number");
  EXPECT_EQ(read("band,brf\nred,0.1,7\n"), f + ":2: 3 cells, the header has 2 columns");
  EXPECT_EQ(read("band,brf\nred,\n"), f + ":2: column 'brf' = '' is not a number");
  EXPECT_EQ(read("band,albedo\nred,0.1\n"), f + ":1: no column 'brf' (the header is 'band,albedo')");
  EXPECT_EQ(read("band,brf\n"), f + ": a header but no rows");
  EXPECT_EQ(read("band,brf\n\"red,0.1\n"), f + ":2: a quoted cell does not end with its closing quote");
  EXPECT_EQ(read("band,brf\n\"red\"x,0.1\n"), f + ":2: a quoted cell does not end with its closing quote");
  EXPECT_EQ(error_of([&] { read_csv_table(dir.path() / "none.csv", {}, {}); }),
            "cannot open '" + (dir.path() / "none.csv").string() + "'");
}
