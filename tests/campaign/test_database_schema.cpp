// The campaign database's schema 2 (the figures after the pointing model):
// recorded from summary.json, and a schema 1 file from before it is read
// (the new columns NULL) and upgraded in place when opened for writing.
#include <gtest/gtest.h>

#include <sqlite3.h>

#include "src/campaign/database.hpp"
#include "support/test_util.hpp"

namespace boresight::campaign {
namespace {

CaseResult resultWithFigures() {
    CaseResult r;
    r.runStatus = "ok";
    auto axes = [](double base) {
        return nlohmann::json{{"xel", {{"static", base}, {"dynamic", base + 0.1}, {"peak", base + 0.2}}},
                              {"el", {{"static", base + 1}, {"dynamic", base + 1.1}, {"peak", base + 1.2}}}};
    };
    r.summary = {{"pe_arcsec", axes(10)},         {"control_arcsec", axes(20)},
                 {"residual_arcsec", axes(30)},   {"pe_corrected_arcsec", axes(40)},
                 {"residual_corrected_arcsec", axes(50)}};
    return r;
}

void sql(const std::string& path, const std::string& statement) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    char* err = nullptr;
    const int rc = sqlite3_exec(db, statement.c_str(), nullptr, nullptr, &err);
    const std::string msg = err ? err : "";
    sqlite3_free(err);
    sqlite3_close(db);
    ASSERT_EQ(rc, SQLITE_OK) << msg;
}

TEST(DatabaseSchema, RecordsTheFiguresAfterThePointingModel) {
    testing::TempDir dir;
    const std::string path = (dir / "c.sqlite").string();
    Database db(path);
    EXPECT_EQ(db.getMeta("schema_version").value_or(""), "2");
    EXPECT_EQ(figureColumns().size(), 30u);
    CaseRow row;
    row.id = "000000000001";
    row.name = "a";
    db.putCase(row);
    db.recordResult(row.id, resultWithFigures());
    const CaseRow back = db.findCase(row.id).value();
    EXPECT_EQ(back.figure("pe_xel_dynamic").value_or(-1), 10.1);
    EXPECT_EQ(back.figure("pe_corrected_el_static").value_or(-1), 41.0);
    EXPECT_EQ(back.figure("residual_corrected_el_peak").value_or(-1), 51.2);
}

TEST(DatabaseSchema, ASchemaOneFileIsReadAndUpgraded) {
    testing::TempDir dir;
    const std::string path = (dir / "old.sqlite").string();
    {
        Database db(path);
        CaseRow row;
        row.id = "000000000001";
        row.name = "a";
        db.putCase(row);
        db.recordResult(row.id, resultWithFigures());
    }
    // Make it the file boresight wrote before schema 2: no corrected columns.
    std::string drop;
    for (const std::string& c : figureColumns())
        if (c.find("_corrected_") != std::string::npos) drop += "ALTER TABLE cases DROP COLUMN " + c + ";";
    sql(path, drop + "UPDATE meta SET value = '1' WHERE key = 'schema_version';");
    {
        Database ro(path, /*readOnly=*/true);
        EXPECT_EQ(ro.getMeta("schema_version").value_or(""), "1");   // read-only: not upgraded
        const CaseRow r = ro.findCase("000000000001").value();
        EXPECT_EQ(r.figure("pe_el_dynamic").value_or(-1), 11.1);
        EXPECT_FALSE(r.figure("pe_corrected_el_dynamic").has_value());
    }
    Database rw(path);
    EXPECT_EQ(rw.getMeta("schema_version").value_or(""), "2");
    CaseRow r = rw.findCase("000000000001").value();
    EXPECT_EQ(r.figure("pe_el_dynamic").value_or(-1), 11.1);
    EXPECT_FALSE(r.figure("pe_corrected_el_dynamic").has_value());   // run before: NULL
    rw.recordResult(r.id, resultWithFigures());
    r = rw.findCase("000000000001").value();
    EXPECT_EQ(r.figure("pe_corrected_el_dynamic").value_or(-1), 41.1);
}

}  // namespace
}  // namespace boresight::campaign
