// Every key the game's code reads is documented: in the F1 overlay's lines, in `walker --help`, in
// docs/demo.md's key table and in its list of --input key names. The handled keys are found in the
// game's sources (each `Key::kName` they use), not in a copy kept by hand, so a key handled in
// code but not described fails here.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "engine/graphics/text_overlay.h"
#include "engine/input/keys.h"
#include "game/key_help.h"
#include "game/options.h"

namespace {

using engine::Key;

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The keys named by `Key::kName` in game/*.cpp.
std::set<Key> HandledKeys() {
  std::set<Key> keys;
  const std::regex use("Key::k([A-Za-z0-9]+)");
  for (const auto& entry : std::filesystem::directory_iterator(WALKER_SOURCE_DIR "/game")) {
    if (entry.path().extension() != ".cpp") continue;
    const std::string text = ReadFile(entry.path());
    for (auto m = std::sregex_iterator(text.begin(), text.end(), use); m != std::sregex_iterator();
         ++m) {
      Key key;
      if ((*m)[1] != "Count" && engine::KeyFromName((*m)[1].str(), &key)) keys.insert(key);
    }
  }
  return keys;
}

// The keys a help column names: script names split at spaces, '/' and ',', plus the group words.
std::set<Key> KeysNamed(const std::string& column) {
  std::set<Key> keys;
  std::string word;
  std::istringstream words(std::regex_replace(column, std::regex("[/,`|]"), " "));
  while (words >> word) {
    Key key;
    if (word == "WASD") {
      keys.insert({Key::kW, Key::kA, Key::kS, Key::kD});
    } else if (word == "arrows" || word == "arrow") {
      keys.insert({Key::kUp, Key::kDown, Key::kLeft, Key::kRight});
    } else if (engine::KeyFromName(word, &key)) {
      keys.insert(key);
    }
  }
  return keys;
}

void ExpectAllNamed(const std::set<Key>& handled, const std::set<Key>& named, const char* where) {
  for (Key key : handled) {
    EXPECT_TRUE(named.count(key)) << "key " << engine::KeyName(key) << " is handled by the game "
                                  << "but not described in " << where;
  }
}

TEST(GameKeys, TheSourcesHandleKeys) {
  // The search itself must find the keys the game is known to read.
  const std::set<Key> handled = HandledKeys();
  EXPECT_GE(handled.size(), 20u);
  EXPECT_TRUE(handled.count(Key::kT) && handled.count(Key::kM) && handled.count(Key::kN));
}

TEST(GameKeys, F1HelpNamesEveryHandledKey) {
  size_t count = 0;
  const walker::HelpLine* lines = walker::HelpLines(&count);
  std::set<Key> named;
  for (size_t i = 0; i < count; ++i) {
    for (Key key : KeysNamed(lines[i].keys)) named.insert(key);
  }
  ExpectAllNamed(HandledKeys(), named, "the F1 help");
}

TEST(GameKeys, UsageNamesEveryHandledKey) {
  const std::string usage = walker::UsageText();
  const size_t table = usage.find("\nkeys ");
  ASSERT_NE(table, std::string::npos) << usage;
  std::set<Key> named, scriptNames;
  std::istringstream lines(usage.substr(table));
  std::string line;
  std::getline(lines, line);
  std::getline(lines, line);
  while (std::getline(lines, line)) {
    // "  KEYS<two or more spaces>action": the keys column ends at the first run of spaces.
    const std::string column = line.substr(2, line.find("  ", 2) - 2);
    for (Key key : KeysNamed(column)) named.insert(key);
  }
  ExpectAllNamed(HandledKeys(), named, "walker --help's key list");
  const size_t names = usage.find("--input key names");
  ASSERT_NE(names, std::string::npos);
  const std::string list = usage.substr(names, usage.find('\n', names) - names);
  ExpectAllNamed(HandledKeys(), KeysNamed(list.substr(list.find(':') + 1)),
                 "walker --help's --input key names");
}

TEST(GameKeys, DemoPageNamesEveryHandledKey) {
  const std::string page = ReadFile(WALKER_SOURCE_DIR "/docs/demo.md");
  std::set<Key> table;
  std::istringstream lines(page);
  std::string line;
  while (std::getline(lines, line)) {
    // The first column of the "| input | does |" table.
    if (line.size() > 2 && line[0] == '|' && line.find("---") == std::string::npos) {
      for (Key key : KeysNamed(line.substr(1, line.find('|', 1) - 1))) table.insert(key);
    }
  }
  ExpectAllNamed(HandledKeys(), table, "docs/demo.md's key table");
  const size_t keys = page.find("Keys: `");
  ASSERT_NE(keys, std::string::npos) << "docs/demo.md lists no --input key names";
  const size_t start = keys + 7;
  ExpectAllNamed(HandledKeys(), KeysNamed(page.substr(start, page.find('`', start) - start)),
                 "docs/demo.md's --input key names");
}

}  // namespace

namespace {

// The F1 panel fits the frame at every size a player is likely to use, starts where it is told
// (under the gem counter, 58 pixels down on frames 400 or more high, 33 below), keeps the overlay's
// full text size where it has room, and each row's action fits inside it (the 960x540 window once
// cut the longest rows off on the right).
TEST(GameKeys, HelpPanelFitsTheFrame) {
  const int sizes[][2] = {{640, 360}, {800, 600}, {960, 540}, {1280, 720}, {1920, 1080}};
  size_t count = 0;
  const walker::HelpLine* lines = walker::HelpLines(&count);
  for (const auto& size : sizes) {
    const int width = size[0], height = size[1];
    const float top = height < 400 ? 33.0f : 58.0f;
    const walker::HelpPanel panel = walker::FitHelpPanel(width, height, top);
    SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
    EXPECT_GE(panel.scale, 1.0f);
    EXPECT_LE(panel.scale, 2.0f);
    EXPECT_GE(panel.x, 0.0f);
    EXPECT_LE(panel.x + panel.width, float(width));
    EXPECT_GE(panel.y, top);
    EXPECT_LE(panel.y + panel.height, float(height));
    EXPECT_LE(panel.firstLineY + float(count) * panel.line, panel.y + panel.height);
    for (size_t i = 0; i < count; ++i) {
      const float keysRight =
          panel.x + panel.pad + engine::TextOverlay::TextWidth(lines[i].keys, panel.scale);
      const float actionLeft = panel.x + panel.pad + panel.keyColumn;
      const float actionRight =
          actionLeft + engine::TextOverlay::TextWidth(lines[i].action, panel.scale);
      EXPECT_LT(keysRight, actionLeft) << lines[i].keys;
      EXPECT_LE(actionRight, panel.x + panel.width) << lines[i].action;
    }
  }
  EXPECT_EQ(walker::FitHelpPanel(1920, 1080, 58.0f).scale, 2.0f);
}

}  // namespace
