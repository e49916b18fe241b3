// A robot's CSV catalogues read and saved as tables: revision conflicts,
// saves refused with the reader's located diagnostics, hostile bodies, and
// use cases checked against the saved catalogue.
#include <algorithm>

#include "server/catalogues.h"
#include "studio_fixture.h"
#include "usecase/csv.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

class CatalogueEndpoints : public StudioServerTest {
protected:
    void SetUp() override {
        StudioServerTest::SetUp();
        const fs::path source = fs::path(OPTIO_SOURCE_DIR);
        fs::copy_file(source / "tests" / "server" / "fixtures" / "usecase_ok_announcer.yaml",
                      project_ / "usecases" / "announcer.yaml", fs::copy_options::overwrite_existing);
        fs::remove_all(project_ / "robots" / "clarc");
        fs::copy(source / "examples" / "robots" / "clarc", project_ / "robots" / "clarc");
    }

    fs::path file(const std::string& name) const { return project_ / "robots" / "clarc" / name; }

    json read(const std::string& catalogue) {
        return body_of(client().Get("/api/robots/clarc/catalogues/" + catalogue));
    }

    // The catalogue as GET gives it, with `row` appended.
    json with_row(const std::string& catalogue, const std::vector<std::string>& row) {
        json table = read(catalogue);
        table["rows"].push_back(row);
        return {{"revision", table["revision"]}, {"columns", table["columns"]}, {"rows", table["rows"]}};
    }

    static std::size_t count_crlf(const std::string& text) {
        std::size_t n = 0;
        for (auto at = text.find("\r\n"); at != std::string::npos; at = text.find("\r\n", at + 2)) ++n;
        return n;
    }

    static bool mentions(const json& diagnostics, const std::string& code, const std::string& word) {
        for (const auto& d : diagnostics) {
            if (d["code"] == code && d["message"].get<std::string>().find(word) != std::string::npos)
                return true;
        }
        return false;
    }
};

TEST_F(CatalogueEndpoints, ReadGivesTheRowsOfTheFileAndItsRevision) {
    const json speech = read("Speech");
    EXPECT_EQ(speech["file"], "robots/clarc/Speech.csv");
    EXPECT_EQ(speech["columns"], json({"id", "type", "text"}));
    EXPECT_EQ(speech["revision"], revision_of(read_text(file("Speech.csv"))));
    EXPECT_TRUE(speech["exists"]);
    EXPECT_EQ(speech["rows"][0][0], "menu_1");
    EXPECT_EQ(speech["rows"][0][2],
              "Today's lunch: lentil soup, grilled hake with vegetables, and yoghurt or fruit.");

    const auto unknown = client().Get("/api/robots/clarc/catalogues/Secrets");
    ASSERT_TRUE(unknown);
    EXPECT_EQ(unknown->status, 404);
    EXPECT_EQ(body_of(unknown)["error"]["code"], "studio.no-catalogue");
    EXPECT_EQ(client().Get("/api/robots/nobody/catalogues/Speech")->status, 404);
}

TEST_F(CatalogueEndpoints, ASavedSpeechIsWrittenAsCsvAndTheNextCheckOfAUseCaseSeesIt) {
    const json before = body_of(post_json("/api/check", {{"id", "announcer"}}));
    EXPECT_FALSE(mentions(before["diagnostics"], "profile.unused-speech-type", "lunch_call"));

    const std::size_t rows = read("Speech")["rows"].size();
    const auto saved =
        put_json("/api/robots/clarc/catalogues/Speech",
                 with_row("Speech", {"lunch_call_1", "lunch_call", "Lunch is served, \"bon appétit\"!"}));
    ASSERT_TRUE(saved);
    ASSERT_EQ(saved->status, 200) << saved->body;
    const std::string text = read_text(file("Speech.csv"));
    EXPECT_EQ(body_of(saved)["revision"], revision_of(text));
    // Speech.csv's CRLF line ends are kept (LF ones in an LF file: the two-saves test).
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), static_cast<long>(count_crlf(text)));
    auto table = usecase::read_csv(text);
    ASSERT_TRUE(table.ok());
    EXPECT_EQ(table->rows.back().cells,
              (std::vector<std::string>{"lunch_call_1", "lunch_call", "Lunch is served, \"bon appétit\"!"}));
    EXPECT_EQ(table->rows.size(), rows + 1);

    // Check and compile read the profile again: the new type is there (unused by any rule yet).
    const json after = body_of(post_json("/api/check", {{"id", "announcer"}}));
    EXPECT_TRUE(mentions(after["diagnostics"], "profile.unused-speech-type", "lunch_call"));
}

TEST_F(CatalogueEndpoints, TwoSavesFromOneRevisionGiveOneConflictAndLoseNothing) {
    write_text(file("Animations.csv"), "name,description\nwave,Wave the arm to greet\n");
    const json first = with_row("Animations", {"bow_deep", "Bow to the audience"});
    const json second = with_row("Animations", {"spin_round", "Turn round"});
    const auto won = put_json("/api/robots/clarc/catalogues/Animations", first);
    ASSERT_TRUE(won);
    ASSERT_EQ(won->status, 200) << won->body;
    const std::string stored = read_text(file("Animations.csv"));

    const auto lost = put_json("/api/robots/clarc/catalogues/Animations", second);
    ASSERT_TRUE(lost);
    EXPECT_EQ(lost->status, 409);
    const json error = body_of(lost)["error"];
    EXPECT_EQ(error["code"], "studio.conflict");
    EXPECT_EQ(error["your_revision"], second["revision"]);
    EXPECT_EQ(error["current_revision"], revision_of(stored));
    EXPECT_EQ(read_text(file("Animations.csv")), stored);
    EXPECT_NE(stored.find("\nbow_deep,Bow to the audience\n"), std::string::npos);
    EXPECT_EQ(stored.find('\r'), std::string::npos) << "the file's LF line ends are kept";

    // "" claims the file is new: refused when it exists; no revision at all is a bad request.
    json blind = second;
    blind["revision"] = "";
    EXPECT_EQ(put_json("/api/robots/clarc/catalogues/Animations", blind)->status, 409);
    blind.erase("revision");
    const auto missing = put_json("/api/robots/clarc/catalogues/Animations", blind);
    EXPECT_EQ(missing->status, 400);
    EXPECT_EQ(body_of(missing)["error"]["field"], "revision");
    EXPECT_EQ(read_text(file("Animations.csv")), stored);
}

TEST_F(CatalogueEndpoints, AnOptionalCatalogueNotYetWrittenIsCreatedFromRevisionEmpty) {
    fs::remove(file("Animations.csv"));
    const json empty = read("Animations");
    EXPECT_FALSE(empty["exists"]);
    EXPECT_EQ(empty["revision"], "");
    EXPECT_EQ(empty["columns"], json({"name", "description"}));
    const auto created = put_json("/api/robots/clarc/catalogues/Animations",
                                  {{"revision", ""},
                                   {"columns", {"name", "description"}},
                                   {"rows", json::array({json::array({"wave", "Wave"})})}});
    ASSERT_TRUE(created);
    EXPECT_EQ(created->status, 200) << created->body;
    EXPECT_EQ(read_text(file("Animations.csv")), "name,description\nwave,Wave\n");
}

TEST_F(CatalogueEndpoints, ASaveThatDoesNotReadIsRefusedWithTheCellOfEachError) {
    const std::string stored = read_text(file("Variables.csv"));
    const auto refused = put_json("/api/robots/clarc/catalogues/Variables",
                                  with_row("Variables", {"door_open", "bolean", "", "level"}));
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->status, 422);
    const json error = body_of(refused)["error"];
    EXPECT_EQ(error["code"], "studio.bad-catalogue");
    ASSERT_EQ(error["diagnostics"].size(), 1u) << error.dump();
    const json& d = error["diagnostics"][0];
    const std::size_t rows = read("Variables")["rows"].size();
    EXPECT_EQ(d["code"], "profile.unknown-type");
    EXPECT_EQ(d["file"], "robots/clarc/Variables.csv");
    EXPECT_EQ(d["line"], rows + 2);  // header, then the rows, then the new one
    EXPECT_EQ(d["column"], std::string("door_open,").size() + 1);
    EXPECT_EQ(d["row"], rows);
    EXPECT_EQ(d["cell"], 1);
    EXPECT_NE(error["message"].get<std::string>().find("Variables.csv:" + std::to_string(rows + 2) + ":11"),
              std::string::npos)
        << error["message"];
    EXPECT_EQ(read_text(file("Variables.csv")), stored);

    // The check route says the same without writing.
    const json checked = body_of(post_json("/api/robots/clarc/catalogues/Variables/check",
                                           with_row("Variables", {"door_open", "bolean", "", "level"})));
    EXPECT_FALSE(checked["ok"]);
    EXPECT_TRUE(mentions(checked["diagnostics"], "profile.unknown-type", "bolean"));
    EXPECT_EQ(read_text(file("Variables.csv")), stored);
}

TEST_F(CatalogueEndpoints, RemovingACommandRobotYamlTimesIsRefusedWithTheYamlLine) {
    json table = read("LowActions");
    json rows = json::array();
    for (const auto& row : table["rows"])
        if (row[0] != "move") rows.push_back(row);
    const auto refused =
        put_json("/api/robots/clarc/catalogues/LowActions",
                 {{"revision", table["revision"]}, {"columns", table["columns"]}, {"rows", rows}});
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->status, 422);
    const json diagnostics = body_of(refused)["error"]["diagnostics"];
    ASSERT_FALSE(diagnostics.empty());
    EXPECT_EQ(diagnostics[0]["code"], "profile.unknown-command-timeout");
    EXPECT_EQ(diagnostics[0]["file"], "robots/clarc/robot.yaml");
    EXPECT_GT(diagnostics[0]["line"].get<int>(), 0);
}

TEST_F(CatalogueEndpoints, AFileWriteOfACatalogueIsCheckedToo) {
    const std::string stored = read_text(file("Speech.csv"));
    const auto refused = put_json("/api/robots/clarc/files/Speech.csv",
                                  {{"text", "id,type,text\nx_1,x,\n"}, {"revision", revision_of(stored)}});
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->status, 422);
    const json d = body_of(refused)["error"]["diagnostics"][0];
    EXPECT_EQ(d["code"], "profile.empty-name");
    EXPECT_EQ(d["line"], 2);
    EXPECT_EQ(d["row"], 0);
    EXPECT_EQ(d["cell"], 2);
    EXPECT_EQ(read_text(file("Speech.csv")), stored);
}

TEST_F(CatalogueEndpoints, HostileBodiesAreRefusedBeforeAnythingIsWritten) {
    const std::string stored = read_text(file("Speech.csv"));
    const json good = with_row("Speech", {"a_1", "a", "A"});
    auto refused_with = [&](json body, int status, const std::string& field) {
        const auto answer = put_json("/api/robots/clarc/catalogues/Speech", body);
        ASSERT_TRUE(answer);
        EXPECT_EQ(answer->status, status) << body.dump().substr(0, 200);
        EXPECT_EQ(body_of(answer)["error"]["field"], field) << answer->body.substr(0, 300);
    };
    json body = good;
    body["rows"] = "a_1,a,A";
    refused_with(body, 400, "rows");
    body = good;
    body["rows"].push_back({"only", "two"});
    refused_with(body, 400, "rows[" + std::to_string(good["rows"].size()) + "]");
    body = good;
    body["rows"][0][1] = 7;
    refused_with(body, 400, "rows[0][1]");
    body = good;
    body["rows"][0][2] = std::string("before\0after", 12);
    refused_with(body, 400, "rows[0][2]");
    body = good;
    body["columns"] = json::array();
    refused_with(body, 400, "columns");
    body = good;
    body["rows"][0][2] = std::string(MAX_CATALOGUE_CELL + 1, 'x');
    refused_with(body, 413, "rows[0][2]");
    body = good;
    body["rows"] = json::array();
    for (std::size_t i = 0; i <= MAX_CATALOGUE_ROWS; ++i) body["rows"].push_back({"a", "b", "c"});
    refused_with(body, 413, "rows");

    // A cell cannot add rows: quotes, commas and line breaks are written quoted and read back as one cell.
    body = with_row("Speech", {"tricky_1", "tricky", "one,\"two\"\nthree_1,three,injected"});
    const auto saved = put_json("/api/robots/clarc/catalogues/Speech", body);
    ASSERT_EQ(saved->status, 200) << saved->body;
    const json back = read("Speech");
    EXPECT_EQ(back["rows"].size(), good["rows"].size());
    EXPECT_EQ(back["rows"].back()[2], "one,\"two\"\nthree_1,three,injected");

    // The studio's checks hold on these routes as on every other.
    httplib::Headers foreign = {{"Origin", "http://evil.example"}};
    const auto cross =
        client().Put("/api/robots/clarc/catalogues/Speech", foreign, good.dump(), "application/json");
    EXPECT_EQ(cross->status, 403);
    EXPECT_EQ(client().Put("/api/robots/clarc/catalogues/Speech", good.dump(), "text/csv")->status, 415);
    EXPECT_EQ(client().Get("/api/robots/bad.name/catalogues/Speech")->status, 400);
    EXPECT_NE(read_text(file("Speech.csv")), stored);  // only the tricky save landed
}

}  // namespace
}  // namespace optio::server::testing
