// RFC 4180 CSV reader: quotes, embedded commas and newlines, CRLF, and
// located errors for each malformed row.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "usecase/csv.h"

namespace optio::usecase {
namespace {

std::string csv_fixture(const std::string& name) {
    return std::string(OPTIO_SOURCE_DIR) + "/tests/usecase/csv/" + name;
}

TEST(Csv, ReadsQuotesEmbeddedCommasNewlinesAndCrlf) {
    auto result = read_csv_file(csv_fixture("csv_ok_rfc4180.csv"));
    ASSERT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
    const CsvTable& table = result.value();
    EXPECT_EQ(table.header.cells, (std::vector<std::string>{"name", "parameters", "description"}));
    ASSERT_EQ(table.rows.size(), 3u);
    EXPECT_EQ(table.rows[0].cells, (std::vector<std::string>{"move", "point", "Go to a point, slowly"}));
    EXPECT_EQ(table.rows[1].cells,
              (std::vector<std::string>{"say", "speech", "Say \"hello\"\r\non two lines"}));
    EXPECT_EQ(table.rows[2].cells, (std::vector<std::string>{"stop", "", ""}));
    // Positions: the row after the two-line field starts on line 5.
    EXPECT_EQ(table.rows[2].line(), 5u);
    EXPECT_EQ(table.span(1, 2).to_string(), csv_fixture("csv_ok_rfc4180.csv") + ":3:12");
    EXPECT_EQ(table.column("description"), 2u);
    EXPECT_EQ(table.column("nope"), std::nullopt);
}

TEST(Csv, LastRecordWithoutNewlineBomAndBlankLines) {
    auto result = read_csv("\xEF\xBB\xBFname,type\n\nx,bool\n\ny,int", "t.csv");
    ASSERT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
    EXPECT_EQ(result->header.cells[0], "name");
    ASSERT_EQ(result->rows.size(), 2u);
    EXPECT_EQ(result->rows[1].cells, (std::vector<std::string>{"y", "int"}));
    EXPECT_EQ(result->rows[1].line(), 5u);
}

TEST(Csv, WriteThenReadGivesTheSameCells) {
    auto original = read_csv_file(csv_fixture("csv_ok_rfc4180.csv"));
    ASSERT_TRUE(original.ok());
    std::string written = write_csv(original.value());
    auto again = read_csv(written, "w.csv");
    ASSERT_TRUE(again.ok()) << format_diagnostics(again.diagnostics());
    ASSERT_EQ(again->rows.size(), original->rows.size());
    for (std::size_t i = 0; i < again->rows.size(); ++i)
        EXPECT_EQ(again->rows[i].cells, original->rows[i].cells);
    EXPECT_EQ(write_csv(again.value()), written);
    // One empty cell on its own would be an empty line: it is quoted.
    CsvTable single;
    single.header.cells = {"name"};
    single.rows.push_back({{""}, {1}, {1}});
    EXPECT_EQ(write_csv(single), "name\r\n\"\"\r\n");
    auto back = read_csv(write_csv(single));
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back->rows.size(), 1u);
}

struct BadCsv {
    const char* file;
    const char* code;
    std::uint32_t line;
    std::uint32_t column;
    const char* message_part;
};

class CsvBadInput : public ::testing::TestWithParam<BadCsv> {};

TEST_P(CsvBadInput, GivesLocatedDiagnostic) {
    const BadCsv& c = GetParam();
    auto result = read_csv_file(csv_fixture(c.file));
    ASSERT_FALSE(result.ok());
    ASSERT_EQ(result.diagnostics().size(), 1u);
    const Diagnostic& d = result.diagnostics().items()[0];
    EXPECT_EQ(d.code, c.code) << format_diagnostic(d);
    EXPECT_EQ(d.span.to_string(),
              csv_fixture(c.file) + ":" + std::to_string(c.line) + ":" + std::to_string(c.column))
        << format_diagnostic(d);
    EXPECT_NE(d.message.find(c.message_part), std::string::npos) << d.message;
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, CsvBadInput,
    ::testing::Values(
        BadCsv{"csv_error_unterminated_quote.csv", "csv.unterminated-quote", 2, 13, "missing closing"},
        BadCsv{"csv_error_column_count.csv", "csv.column-count", 3, 27,
               "row has 4 field(s), the header has 3"},
        BadCsv{"csv_error_too_few_fields.csv", "csv.column-count", 3, 1,
               "row has 1 field(s), the header has 2"},
        BadCsv{"csv_error_quote_in_field.csv", "csv.quote-in-field", 2, 27, "quote inside"},
        BadCsv{"csv_error_text_after_quote.csv", "csv.text-after-quote", 2, 20, "after a closing quote"},
        BadCsv{"csv_error_duplicate_column.csv", "csv.duplicate-column", 1, 11, "duplicate column 'name'"},
        BadCsv{"csv_error_empty.csv", "csv.empty", 1, 1, "header row is required"},
        BadCsv{"csv_error_empty_column_name.csv", "csv.empty-column-name", 1, 6, "empty column name"}),
    [](const auto& case_info) {
        std::string name = case_info.param.file;
        return name.substr(10, name.size() - 10 - 4);
    });

TEST(Csv, MissingFile) {
    auto result = read_csv_file(csv_fixture("nope.csv"));
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.diagnostics().items()[0].code, "csv.missing-file");
    auto folder = read_csv_file(csv_fixture(""));  // a directory is not a CSV file
    ASSERT_FALSE(folder.ok());
    EXPECT_EQ(folder.diagnostics().items()[0].code, "csv.missing-file");
}

}  // namespace
}  // namespace optio::usecase
