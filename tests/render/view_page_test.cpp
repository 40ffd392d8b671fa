// The viewer page (render/view_page.hpp) of a hand-built map: one file with
// nothing to fetch, whose data decodes to the map's own visibility and FOV
// sets, grid, edges and polygons, with the picture's colours and legend; an
// episode and a policy that do not fit the map are refused; text from the
// inputs cannot end the page's script.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "foresight/render/graph_facts.hpp"
#include "foresight/render/legend.hpp"
#include "foresight/render/packed_arrays.hpp"
#include "foresight/render/view_page.hpp"
#include "render/render_map_fixture.hpp"

namespace foresight::render {
namespace {

using json = nlohmann::json;

constexpr const char* kDataStart = "<script type=\"application/json\" id=\"foresight-data\">";

json page_data(const std::string& page) {
  const std::size_t s = page.find(kDataStart);
  EXPECT_NE(s, std::string::npos);
  const std::size_t from = s + std::strlen(kDataStart);
  const std::size_t e = page.find("</script>", from);
  EXPECT_NE(e, std::string::npos);
  return json::parse(page.substr(from, e - from));
}

template <class T>
std::vector<T> unpack(const json& text) {
  const std::string bytes = base64_decode(text.get<std::string>()).value();
  EXPECT_EQ(bytes.size() % sizeof(T), 0u);
  std::vector<T> out(bytes.size() / sizeof(T));
  std::memcpy(out.data(), bytes.data(), bytes.size());  // the test host is little-endian, as the page's readers
  return out;
}

std::vector<std::vector<NodeId>> id_lists(const json& j) {
  EXPECT_EQ(j["width"], 2);
  const auto offsets = unpack<std::uint32_t>(j["offsets"]);
  const auto ids = unpack<std::uint16_t>(j["ids"]);
  std::vector<std::vector<NodeId>> lists;
  for (std::size_t k = 0; k + 1 < offsets.size(); ++k) {
    lists.emplace_back();
    for (std::uint32_t i = offsets[k]; i < offsets[k + 1]; ++i) lists.back().push_back(NodeId(ids[i]));
  }
  return lists;
}

class ViewPage : public ::testing::Test {
 protected:
  CompiledMap map_ = test::render_map_fixture();
  std::string page(const ViewPageOptions& o) const { return view_page_html(map_, o); }
};

TEST_F(ViewPage, IsOneFileWithNothingToFetch) {
  const std::string html = page({"tiny"});
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("default-src 'none'"), std::string::npos) << "the policy that forbids every request";
  for (const char* external : {"http://", "https://", " src=", "@import", "url("})
    EXPECT_EQ(html.find(external), std::string::npos) << external;
  EXPECT_NE(html.find("window.foresight"), std::string::npos) << "the script is inlined";
  EXPECT_NE(html.find("#panel"), std::string::npos) << "the style is inlined";
  EXPECT_EQ(html.find("@FORESIGHT_"), std::string::npos) << "every marker is filled";
}

// nav2's origin yaw reaches the page, which turns the grid image by it
// (render/web/viewer.js); a map without one carries no key.
TEST_F(ViewPage, CarriesTheOriginYawOfARotatedMap) {
  EXPECT_FALSE(page_data(page({"tiny"}))["map"].contains("origin_yaw_rad"));
  CompiledMap turned = map_;
  turned.grid.origin_yaw_rad = 0.9;
  const json d = page_data(view_page_html(turned, {"tiny"}));
  EXPECT_EQ(d["map"]["origin_yaw_rad"], 0.9);
}

TEST_F(ViewPage, DataDecodesToTheMap) {
  const json d = page_data(page({"tiny"}));
  EXPECT_EQ(d["map"]["name"], "tiny");
  EXPECT_EQ(d["nodes"]["count"], 4);
  EXPECT_EQ(d["edges"]["count"], 3);
  EXPECT_EQ(id_lists(d["visibility"]), map_.visible_nodes);
  EXPECT_EQ(id_lists(d["fov"]), map_.fov_nodes);
  // The grid's runs give back every cell.
  const auto values = unpack<std::uint8_t>(d["map"]["grid"]["values"]);
  const auto lengths = unpack<std::uint16_t>(d["map"]["grid"]["lengths"]);
  std::vector<CellState> cells;
  for (std::size_t i = 0; i < values.size(); ++i) cells.insert(cells.end(), lengths[i], CellState(values[i]));
  EXPECT_EQ(cells, map_.grid.cells);
  // Edges: ends, the picture's classes (robot, human-only, impassable) and the polyline from u.
  EXPECT_EQ(unpack<std::uint32_t>(d["edges"]["u"]), (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(unpack<std::uint8_t>(d["edges"]["class"]), (std::vector<std::uint8_t>{1, 2, 0}));
  EXPECT_EQ(unpack<double>(d["edges"]["length_m"]), (std::vector<double>{1.0, 1.0, 1.0}));
  const auto xy = unpack<float>(d["edges"]["path_xy"]);
  ASSERT_EQ(xy.size(), 12u);  // straight edges: two points each
  EXPECT_FLOAT_EQ(xy[0], 1.0F);
  EXPECT_FLOAT_EQ(xy[2], 2.0F);
  // Visibility polygons in 16-bit steps: within half a step of the map's.
  const json& p = d["polygons"];
  const double q = p["quantum_m"].get<double>();
  EXPECT_LT(q, 1e-3);
  const auto offsets = unpack<std::uint32_t>(p["offsets"]);
  const auto qxy = unpack<std::uint16_t>(p["xy_u16"]);
  ASSERT_EQ(offsets, (std::vector<std::uint32_t>{0, 4, 4, 4, 4}));
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(p["origin_x_m"].get<double>() + qxy[2 * i] * q, map_.visibility_polygons[0][i].x_m, q / 2 + 1e-12);
    EXPECT_NEAR(p["origin_y_m"].get<double>() + qxy[2 * i + 1] * q, map_.visibility_polygons[0][i].y_m, q / 2 + 1e-12);
  }
  EXPECT_TRUE(d["episode"].is_null());
  EXPECT_TRUE(d["policy"].is_null());
}

// The page's colours and legend are the picture's.
TEST_F(ViewPage, SharesThePicturesColoursAndLegend) {
  const json s = page_data(page({"tiny"}))["style"];
  EXPECT_EQ(s["colors"]["robot"], "#0d47a1");
  EXPECT_EQ(s["colors"]["occupied"], "#3c3c3c");
  EXPECT_EQ(s["scale"].front(), "#ffffcc");
  EXPECT_EQ(s["edges"][1]["class"], "robot");
  EXPECT_EQ(s["edges"][1]["color"], "#7d9a86");
  const std::vector<LegendItem> items = map_legend_items(map_, RenderOptions{}, Focus{}, human_components(map_), 0.0);
  ASSERT_EQ(s["legend"].size(), items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    EXPECT_EQ(s["legend"][i]["label"], items[i].label);
    EXPECT_EQ(s["legend"][i]["swatch"], swatch_name(items[i].swatch));
  }
  EXPECT_EQ(s["wording"]["visible_ring"], "visible from K: O_k");
}

TEST_F(ViewPage, CarriesAnEpisodeAndRefusesOneOfAnotherMap) {
  ViewEpisode e;
  e.title = "two steps";
  for (int i = 0; i < 2; ++i) {
    ViewStep s;
    s.time_s = 1.5 * i;
    s.robot = {1.0 + i, 1.5, 0.0};
    s.person = {4.0, 1.5};
    s.mode = "searching";
    s.action = "move";
    s.goal = NodeId(3);
    s.belief = i;
    e.steps.push_back(s);
    e.beliefs.push_back({i, {0.25F, 0.25F, 0.25F, 0.25F}});
  }
  e.events.push_back({1, ViewEventKind::kFound, {4.0, 1.5}, "found", NodeId()});
  ViewPageOptions o{"tiny"};
  o.episode = &e;
  const json ep = page_data(page(o))["episode"];
  EXPECT_EQ(ep["count"], 2);
  EXPECT_EQ(unpack<float>(ep["beliefs"]["weights"]).size(), 8u);
  EXPECT_EQ(unpack<std::int32_t>(ep["goal"]), (std::vector<std::int32_t>{3, 3}));
  EXPECT_EQ(unpack<std::uint8_t>(ep["mode"]), (std::vector<std::uint8_t>{0, 0}));
  EXPECT_EQ(ep["events"][0]["kind"], "found");
  e.beliefs[1].node_weight.push_back(0.0F);  // five weights for four nodes
  EXPECT_THROW(page(o), std::invalid_argument);
  e.beliefs[1].node_weight.pop_back();
  e.steps[0].goal = NodeId(4);
  EXPECT_THROW(page(o), std::invalid_argument);
  e.steps.clear();
  EXPECT_THROW(page(o), std::invalid_argument);
}

TEST_F(ViewPage, RefusesAPolicyOfAnotherSize) {
  ViewPolicy p;
  p.moves.resize(4);
  p.tables.push_back({"desk", std::vector<std::uint8_t>(16, 0), std::vector<std::uint8_t>(16, 0)});
  ViewPageOptions o{"tiny"};
  o.policy = &p;
  EXPECT_EQ(page_data(page(o))["policy"]["tables"][0]["start"], "desk");
  p.tables[0].rule.resize(9);
  EXPECT_THROW(page(o), std::invalid_argument);
  p.tables[0].rule.resize(16);
  p.moves.resize(3);
  EXPECT_THROW(page(o), std::invalid_argument);
}

TEST_F(ViewPage, TextFromTheInputsCannotEndTheScript) {
  const std::string name = "a</script><script>alert(1)</script>&\"";
  const std::string html = page({name});
  EXPECT_EQ(html.find("alert(1)</script>"), std::string::npos);
  EXPECT_EQ(page_data(html)["map"]["name"], name);
  EXPECT_NE(html.find("<title>a&lt;/script&gt;"), std::string::npos);
}

}  // namespace
}  // namespace foresight::render
