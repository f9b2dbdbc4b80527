#include <gtest/gtest.h>

#include "util/json_doc.h"

using namespace cl;

TEST(JsonDoc, RecordsLineAndColumnOfKeysAndValues) {
  std::string text = "{\n  \"a\": 1,\n  \"b\": {\"c\": [10, 20,\n   30]}\n}\n";
  auto doc = JsonDoc::parse(text, "f.json");
  JsonNode c2 = doc->root().at("b").at("c").at(2);
  EXPECT_EQ(c2.loc().line, 4);
  EXPECT_EQ(c2.loc().col, 4);
  JsonNode b = doc->root().at("b");
  EXPECT_EQ(b.keyLoc().line, 3);
  EXPECT_EQ(b.keyLoc().col, 3);
  EXPECT_EQ(b.loc().col, 8);
  EXPECT_EQ(c2.name(), "b.c[2]");
}

TEST(JsonDoc, SyntaxErrorHasPlace) {
  try {
    JsonDoc::parse("{\n  \"a\": 1,\n  \"b\": tru\n}", "bad.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, "bad.json");
    EXPECT_EQ(e.loc().line, 3);
    EXPECT_NE(e.formatted().find("error: bad.json:3:"), std::string::npos) << e.formatted();
  }
}

TEST(JsonDoc, UnknownKeyIsNamedAtItsPlace) {
  auto doc = JsonDoc::parse("{\"name\": \"x\",\n \"smapling\": 1}", "s.json");
  try {
    doc->root().allowOnly({"name", "sampling"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted().substr(0, 19), "error: s.json:2:2: ");
    EXPECT_NE(e.message().find("'smapling'"), std::string::npos);
  }
}

TEST(JsonDoc, EscapedKeysAndStringsDoNotConfuseTheScanner) {
  std::string text = R"({"a\"}": "x]},{", "b/c": [1, {"d": "\u00e9"}], "e": 2})";
  auto doc = JsonDoc::parse(text, "");
  JsonNode e = doc->root().at("e");
  EXPECT_EQ(e.loc().col, static_cast<int>(text.find("2}") + 1));
  EXPECT_EQ(doc->root().at("b/c").at(1).at("d").string(), "\xc3\xa9");
}

TEST(JsonDoc, TypedReadsFailWithTheKeyName) {
  auto doc = JsonDoc::parse(R"({"k": "5", "n": 1.5})", "t.json");
  EXPECT_THROW(doc->root().at("k").number(), InputError);
  EXPECT_THROW(doc->root().at("n").integer(), InputError);
  try {
    doc->root().at("k").number();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("k must be a number"), std::string::npos) << e.message();
  }
}

// 100,000 nested arrays took 13 GB (every value's pointer is kept, and its length
// grows with the depth) and could overflow the stack: refused up front, at the
// bracket that goes one level too deep, brackets inside strings not counted.
TEST(JsonDoc, NestingDeeperThanTheLimitIsRefusedAtItsBracket) {
  std::string ok = "{\"s\": \"[[[[\\\"[[\", \"a\": " + std::string(kMaxJsonDepth - 1, '[') +
                   std::string(kMaxJsonDepth - 1, ']') + "}";
  EXPECT_NO_THROW(JsonDoc::parse(ok, "ok.json"));
  std::string deep = "{\"a\":\n  " + std::string(100000, '[') + std::string(100000, ']') + "}";
  try {
    JsonDoc::parse(deep, "deep.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(), "error: deep.json:2:" + std::to_string(2 + kMaxJsonDepth) + ": JSON nested deeper than " +
                                 std::to_string(kMaxJsonDepth) + " levels");
  }
}
