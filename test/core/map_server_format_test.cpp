#include "swarm_coverage/core/map_server_format.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <fstream>
#include <sstream>

#include "format_test_helpers.h"

namespace swarm_coverage {
namespace {

using test::blockedCells;
using test::mapData;

std::string readData(const std::string& name) {
  std::ifstream in(mapData(name), std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  EXPECT_TRUE(in.good() || in.eof()) << name;
  return out.str();
}

const char* const kYaml =
    "image: map.pgm\nresolution: 0.05\norigin: [-1.5, 2.25, 0.0]\nnegate: 0\noccupied_thresh: 0.65\n"
    "free_thresh: 0.196\n";

// ------------------------------------------------------------------------------------------ YAML

TEST(MapServerYaml, ReadsAllKeys) {
  const MapServerMetadata m = parseMapServerYaml(std::string(kYaml) + "mode: scale\n", "m.yaml");
  EXPECT_EQ(m.image, "map.pgm");
  EXPECT_EQ(m.image_line, 1);
  EXPECT_DOUBLE_EQ(m.resolution, 0.05);
  EXPECT_DOUBLE_EQ(m.origin_x, -1.5);
  EXPECT_DOUBLE_EQ(m.origin_y, 2.25);
  EXPECT_DOUBLE_EQ(m.occupied_thresh, 0.65);
  EXPECT_DOUBLE_EQ(m.free_thresh, 0.196);
  EXPECT_FALSE(m.negate);
  EXPECT_EQ(m.mode, MapServerMode::kScale);
}

TEST(MapServerYaml, AcceptsCommentsQuotesCrlfAnyKeyOrderAndUnknownKeys) {
  const MapServerMetadata m = parseMapServerYaml(
      "# a map\r\n---\r\nfree_thresh: 0.1   # comment\r\noccupied_thresh: '0.9'\r\nimage: \"dir/my map#1.png\"\r\n"
      "resolution: 2\r\norigin: [ 1 , \"2\", 0 ]\r\nnegate: true\r\nmode: raw\r\nextra: [a, b]\r\n",
      "m.yaml");
  EXPECT_EQ(m.image, "dir/my map#1.png");
  EXPECT_EQ(m.image_line, 5);
  EXPECT_DOUBLE_EQ(m.resolution, 2.0);
  EXPECT_DOUBLE_EQ(m.origin_x, 1.0);
  EXPECT_DOUBLE_EQ(m.origin_y, 2.0);
  EXPECT_DOUBLE_EQ(m.occupied_thresh, 0.9);
  EXPECT_DOUBLE_EQ(m.free_thresh, 0.1);
  EXPECT_TRUE(m.negate);
  EXPECT_EQ(m.mode, MapServerMode::kRaw);
}

TEST(MapServerYaml, NegateAndModeHaveDefaults) {
  const MapServerMetadata m = parseMapServerYaml(
      "image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n", "m.yaml");
  EXPECT_FALSE(m.negate);
  EXPECT_EQ(m.mode, MapServerMode::kTrinary);
}

// kYaml with line `line` (1-based) replaced; "" drops it.
std::string yamlWith(int line, const std::string& replacement) {
  std::istringstream in(kYaml);
  std::string out;
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) {
    if (n == line) {
      if (!replacement.empty()) out += replacement + "\n";
    } else {
      out += text + "\n";
    }
  }
  return out;
}

TEST(MapServerYaml, RejectsMissingKeys) {
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(1, ""), "m.yaml"), "m.yaml", 0, "missing required key 'image'");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(2, ""), "m.yaml"), "m.yaml", 0, "'resolution'");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(3, ""), "m.yaml"), "m.yaml", 0, "'origin'");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(5, ""), "m.yaml"), "m.yaml", 0, "'occupied_thresh'");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(6, ""), "m.yaml"), "m.yaml", 0, "'free_thresh'");
  EXPECT_MAP_ERROR(parseMapServerYaml("", "m.yaml"), "m.yaml", 0, "missing required key");
}

TEST(MapServerYaml, RejectsBadNumbersAndValues) {
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(2, "resolution: fast"), "m.yaml"), "m.yaml", 2, "bad number 'fast'");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(2, "resolution: 0"), "m.yaml"), "m.yaml", 2, "must be > 0");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(2, "resolution: -1"), "m.yaml"), "m.yaml", 2, "must be > 0");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(2, "resolution: 1e999"), "m.yaml"), "m.yaml", 2, "bad number");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(2, "resolution: nan"), "m.yaml"), "m.yaml", 2, "bad number");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(2, "resolution: [1, 2]"), "m.yaml"), "m.yaml", 2, "single value");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(3, "origin: 1.0"), "m.yaml"), "m.yaml", 3, "[x, y, yaw]");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(3, "origin: [1.0, 2.0]"), "m.yaml"), "m.yaml", 3, "[x, y, yaw]");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(3, "origin: [1.0, y, 0]"), "m.yaml"), "m.yaml", 3, "bad number 'y'");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(3, "origin: [0, 0, 0.5]"), "m.yaml"), "m.yaml", 3,
                   "yaw != 0 not supported");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(4, "negate: maybe"), "m.yaml"), "m.yaml", 4, "bad negate");
  EXPECT_MAP_ERROR(parseMapServerYaml(std::string(kYaml) + "mode: fancy\n", "m.yaml"), "m.yaml", 7, "bad mode");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(1, "image: ''"), "m.yaml"), "m.yaml", 1, "empty image path");
}

TEST(MapServerYaml, RejectsThresholdsOutOfRangeOrOutOfOrder) {
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(5, "occupied_thresh: 1.5"), "m.yaml"), "m.yaml", 5, "outside [0, 1]");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(6, "free_thresh: -0.1"), "m.yaml"), "m.yaml", 6, "outside [0, 1]");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(6, "free_thresh: 0.65"), "m.yaml"), "m.yaml", 6,
                   "free_thresh must be smaller than occupied_thresh");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(6, "free_thresh: 0.8"), "m.yaml"), "m.yaml", 6, "smaller");
}

TEST(MapServerYaml, RejectsSyntaxItDoesNotSupport) {
  EXPECT_MAP_ERROR(parseMapServerYaml(std::string(kYaml) + "resolution: 0.1\n", "m.yaml"), "m.yaml", 7,
                   "duplicate key 'resolution'");
  EXPECT_MAP_ERROR(parseMapServerYaml(std::string(kYaml) + "params:\n  size: 3\n", "m.yaml"), "m.yaml", 7,
                   "has no value");
  EXPECT_MAP_ERROR(parseMapServerYaml("  image: a.pgm\n", "m.yaml"), "m.yaml", 1, "nested YAML");
  EXPECT_MAP_ERROR(parseMapServerYaml(std::string(kYaml) + "just some words\n", "m.yaml"), "m.yaml", 7,
                   "expected 'key: value'");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(3, "origin: [1.0, 2.0, 0"), "m.yaml"), "m.yaml", 3, "unterminated list");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(3, "origin: [[1.0], 2.0, 0]"), "m.yaml"), "m.yaml", 3, "nested");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(1, "image: \"map.pgm"), "m.yaml"), "m.yaml", 1, "unterminated quoted");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(1, "image: 'a' b"), "m.yaml"), "m.yaml", 1, "after the closing quote");
  EXPECT_MAP_ERROR(parseMapServerYaml(yamlWith(1, "image: {a: 1}"), "m.yaml"), "m.yaml", 1, "unsupported YAML value");
  EXPECT_MAP_ERROR(parseMapServerYaml("- a\n", "m.yaml"), "m.yaml", 1, "sequences");
}

// ------------------------------------------------------------------------------------------ PGM

TEST(Pgm, DecodesP5) {
  const GrayImage image =
      parsePgm(std::string("P5\n# c\n3 2\n255\n") + std::string("\xFE\x00\xCD\xCE\x64\xFF", 6), "a.pgm");
  EXPECT_EQ(image.width, 3);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{254, 0, 205, 206, 100, 255}));
}

TEST(Pgm, DecodesP2WithScaling) {
  // maxval 15: v * 255 / 15 rounded -> 15 -> 255, 14 -> 238, 7 -> 119, 0 -> 0.
  const GrayImage image = parsePgm("P2\n# c\n3 2\n15\n15 0 14\n7 15\n0\n", "a.pgm");
  EXPECT_EQ(image.width, 3);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{255, 0, 238, 119, 255, 0}));
}

TEST(Pgm, Decodes16BitP5) {
  // Big-endian samples; 65535 -> 255, 0 -> 0, 65000 -> 65000 * 255 / 65535 = 252.9 -> 253.
  const GrayImage image = parsePgm(std::string("P5 3 1 65535\n") + std::string("\xFF\xFF\x00\x00\xFD\xE8", 6), "a.pgm");
  EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{255, 0, 253}));
}

TEST(Pgm, RejectsBadHeaders) {
  EXPECT_MAP_ERROR(parsePgm("", "a.pgm"), "a.pgm", 1, "not a PGM");
  EXPECT_MAP_ERROR(parsePgm("P6\n1 1\n255\n\x01", "a.pgm"), "a.pgm", 1, "not a PGM");
  EXPECT_MAP_ERROR(parsePgm("P55 1 1 255\n\x01", "a.pgm"), "a.pgm", 1, "not a PGM");
  EXPECT_MAP_ERROR(parsePgm("P5\n3 x\n255\n", "a.pgm"), "a.pgm", 2, "bad PGM height 'x'");
  EXPECT_MAP_ERROR(parsePgm("P5\n# only a comment\n", "a.pgm"), "a.pgm", 3, "missing width");
  EXPECT_MAP_ERROR(parsePgm("P5\n3 2\n0\n", "a.pgm"), "a.pgm", 3, "maxval must be in 1..65535");
  EXPECT_MAP_ERROR(parsePgm("P5\n3 2\n70000\n", "a.pgm"), "a.pgm", 3, "maxval");
  EXPECT_MAP_ERROR(parsePgm("P5\n0 2\n255\n", "a.pgm"), "a.pgm", 2, "must be positive");
  EXPECT_MAP_ERROR(parsePgm("P5\n20000 20000\n255\n", "a.pgm"), "a.pgm", 2, "too large");
  EXPECT_MAP_ERROR(parsePgm("P5\n99999999999999999999 2\n255\n", "a.pgm"), "a.pgm", 2, "too large");
}

TEST(Pgm, RejectsTruncatedOrOutOfRangePixels) {
  EXPECT_MAP_ERROR(parsePgm(std::string("P5\n3 2\n255\n") + "\x01\x02\x03\x04", "a.pgm"), "a.pgm", 0,
                   "truncated PGM pixel data: expected 6 bytes, found 4");
  EXPECT_MAP_ERROR(parsePgm("P5\n3 2\n255", "a.pgm"), "a.pgm", 3, "no pixel data");
  EXPECT_MAP_ERROR(parsePgm(std::string("P5\n2 1\n15\n") + "\x0F\x10", "a.pgm"), "a.pgm", 0, "value 16 > maxval 15");
  EXPECT_MAP_ERROR(parsePgm("P2\n2 2\n15\n0 15\n16 0\n", "a.pgm"), "a.pgm", 5, "value 16 > maxval 15");
  EXPECT_MAP_ERROR(parsePgm("P2\n2 2\n255\n0 255\n0\n", "a.pgm"), "a.pgm", 6, "expected 4 values, found 3");
  EXPECT_MAP_ERROR(parsePgm("P2\n2 2\n255\n0 255\n0 zz\n", "a.pgm"), "a.pgm", 5, "bad PGM pixel value 'zz'");
  EXPECT_MAP_ERROR(parsePgm("P2\n200 200\n255\n0 1\n", "a.pgm"), "a.pgm", 3, "truncated");
}

// ------------------------------------------------------------------------------------------ PNG

TEST(Png, DecodesGray) {
  const GrayImage image = parsePng(readData("server_gray.png"), "g.png");
  EXPECT_EQ(image.width, 2);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{255, 0, 206, 100}));
}

TEST(Png, DecodesAdam7Interlaced) {
  EXPECT_EQ(parsePng(readData("server_gray_interlaced.png"), "i.png").pixels,
            (std::vector<std::uint8_t>{255, 0, 206, 100}));
}

TEST(Png, Decodes16BitGrayByItsHighByte) {
  EXPECT_EQ(parsePng(readData("server_gray16.png"), "g.png").pixels, (std::vector<std::uint8_t>{255, 0}));
}

TEST(Png, Decodes1BitGray) {
  EXPECT_EQ(parsePng(readData("server_gray_1bit.png"), "g.png").pixels,
            (std::vector<std::uint8_t>{255, 0, 255, 255, 0, 0, 0, 0}));
}

TEST(Png, AveragesRgbChannels) {
  // (255,255,255) -> 255; (0,0,0) -> 0; (255,0,0) -> 85; (200,255,255) -> 710 / 3 = 236.
  EXPECT_EQ(parsePng(readData("server_rgb.png"), "c.png").pixels, (std::vector<std::uint8_t>{255, 0, 85, 236}));
}

TEST(Png, ExcludesAlpha) {
  // Transparent white stays white; opaque black stays black.
  EXPECT_EQ(parsePng(readData("server_rgba.png"), "c.png").pixels, (std::vector<std::uint8_t>{255, 0}));
  EXPECT_EQ(parsePng(readData("server_gray_alpha.png"), "c.png").pixels, (std::vector<std::uint8_t>{255, 0}));
}

TEST(Png, ExpandsPalettes) {
  // Indices [1, 0] into the palette [black, white].
  EXPECT_EQ(parsePng(readData("server_palette.png"), "p.png").pixels, (std::vector<std::uint8_t>{255, 0}));
}

TEST(Png, RejectsBrokenFiles) {
  EXPECT_MAP_ERROR(parsePng("", "b.png"), "b.png", 0, "not a PNG");
  EXPECT_MAP_ERROR(parsePng("P5\n1 1\n255\n\x00", "b.png"), "b.png", 0, "not a PNG");
  EXPECT_MAP_ERROR(parsePng(readData("server_truncated.png"), "b.png"), "b.png", 0, "truncated");
  EXPECT_MAP_ERROR(parsePng(readData("server_random_bytes.png"), "b.png"), "b.png", 0, "PNG");
  EXPECT_MAP_ERROR(parsePng(readData("server_bad_crc.png"), "b.png"), "b.png", 0, "CRC");
  const std::string png = readData("server_gray.png");
  EXPECT_MAP_ERROR(parsePng(png.substr(0, png.size() - 20), "b.png"), "b.png", 0, "truncated");
}

TEST(Png, RejectsChunksLongerThanTheFile) {
  // Found by the fuzzer: a chunk length of ~700 MB made libpng allocate it before reading.
  std::string png = readData("server_gray.png");
  png[33] = '\x29';  // length of the chunk after IHDR: 0x2900000e
  EXPECT_MAP_ERROR(parsePng(png, "b.png"), "b.png", 0, "claims");
}

TEST(Png, RejectsHugeImagesWithTooLittleData) {
  // An 8000 x 8000 gray image (within the size limits) whose IDAT holds the data of the 2 x 2 one.
  std::string png = readData("server_gray.png");
  const char big[8] = {0, 0, 0x1F, 0x40, 0, 0, 0x1F, 0x40};
  png.replace(16, 8, big, 8);
  const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(png.data() + 12), 17);  // IHDR type + data
  for (int k = 0; k < 4; ++k) png[29 + k] = static_cast<char>((crc >> (24 - 8 * k)) & 0xFF);
  EXPECT_MAP_ERROR(parsePng(png, "b.png"), "b.png", 0, "too little compressed pixel data");
}

TEST(MapImage, ChoosesTheDecoderByMagicBytes) {
  EXPECT_EQ(parseMapImage(readData("server_gray.png"), "x.pgm").width, 2);
  EXPECT_EQ(parseMapImage("P2 1 1 255 7", "x.png").pixels, (std::vector<std::uint8_t>{7}));
  EXPECT_MAP_ERROR(parseMapImage("GIF89a", "x.gif"), "x.gif", 0, "unsupported image format");
}

// ------------------------------------------------------------------------------------------ thresholds

TEST(MapFromImage, ThresholdsLikeMapServerAndBlocksUnknown) {
  GrayImage image;
  image.width = 3;
  image.height = 2;
  // occ = (255 - v) / 255: 254 -> 0.004 free; 0 -> 1 occupied; 205 -> 0.19608 (not < 0.196) unknown;
  // 206 -> 0.19216 free; 100 -> 0.608 unknown; 255 -> 0 free.
  image.pixels = {254, 0, 205, 206, 100, 255};
  MapServerMetadata m = parseMapServerYaml(kYaml, "m.yaml");
  const GridMap map = mapFromImage(image, m);
  EXPECT_EQ(map.width(), 3);
  EXPECT_EQ(map.height(), 2);
  EXPECT_EQ(blockedCells(map), (std::vector<VertexId>{1, 2, 4}));
  EXPECT_DOUBLE_EQ(map.cellSize(), 0.05);
  EXPECT_DOUBLE_EQ(map.originX(), -1.5);
  EXPECT_DOUBLE_EQ(map.originY(), 2.25);

  // negate: occ = v / 255: only v = 0 is free (occ 0); 100 -> 0.39 unknown.
  m.negate = true;
  EXPECT_EQ(blockedCells(mapFromImage(image, m)), (std::vector<VertexId>{0, 2, 3, 4, 5}));

  // Exactly at occupied_thresh is not occupied but unknown (blocked all the same); just below free_thresh is free.
  m.negate = false;
  m.occupied_thresh = 155.0 / 255.0;    // v = 100 -> occ = 155/255, not > thresh
  m.free_thresh = 50.0 / 255.0 + 1e-9;  // v = 205 -> occ = 50/255 < thresh: free
  EXPECT_EQ(blockedCells(mapFromImage(image, m)), (std::vector<VertexId>{1, 4}));
  // Exactly at free_thresh is not free (occ < free_thresh is required): v = 205 is unknown, so blocked.
  m.free_thresh = (255 - 205) / 255.0;
  EXPECT_EQ(blockedCells(mapFromImage(image, m)), (std::vector<VertexId>{1, 2, 4}));
}

TEST(MapFromImage, ModesScaleAndRawGiveTheSameBinaryMap) {
  GrayImage image;
  image.width = 3;
  image.height = 2;
  image.pixels = {254, 0, 205, 206, 100, 255};
  MapServerMetadata m = parseMapServerYaml(kYaml, "m.yaml");
  const GridMap trinary = mapFromImage(image, m);
  m.mode = MapServerMode::kScale;
  EXPECT_EQ(mapFromImage(image, m), trinary);
  m.mode = MapServerMode::kRaw;
  EXPECT_EQ(mapFromImage(image, m), trinary);
}

// ------------------------------------------------------------------------------------------ saving

TEST(MapServerSave, PgmIsP5WithFree254AndBlocked0) {
  GridMap map(2, 2);
  map.setBlocked(0, 1, true);
  EXPECT_EQ(formatPgm(map), std::string("P5\n2 2\n255\n\xFE\x00\xFE\xFE", 15));
}

TEST(MapServerSave, YamlRoundTripsResolutionAndOrigin) {
  GridMap map(2, 2);
  map.setCellSize(0.1);
  map.setOrigin(-3.3, 1e-3);
  const std::string yaml = formatMapServerYaml(map, "my map.pgm");
  const MapServerMetadata m = parseMapServerYaml(yaml, "o.yaml");
  EXPECT_EQ(m.image, "my map.pgm");
  EXPECT_EQ(m.resolution, 0.1);
  EXPECT_EQ(m.origin_x, -3.3);
  EXPECT_EQ(m.origin_y, 1e-3);
  EXPECT_DOUBLE_EQ(m.occupied_thresh, 0.65);
  EXPECT_DOUBLE_EQ(m.free_thresh, 0.196);
  EXPECT_FALSE(m.negate);
  EXPECT_NE(yaml.find("resolution: 0.1\n"), std::string::npos) << yaml;
}

TEST(MapServerSave, ImageRoundTrip) {
  GridMap map(3, 2);
  map.setBlocked(0, 0, true);
  map.setBlocked(1, 2, true);
  map.setCellSize(0.25);
  map.setOrigin(1.0, -2.0);
  const MapServerMetadata m = parseMapServerYaml(formatMapServerYaml(map, "x.pgm"), "o.yaml");
  EXPECT_EQ(mapFromImage(parsePgm(formatPgm(map), "x.pgm"), m), map);
}

}  // namespace
}  // namespace swarm_coverage
