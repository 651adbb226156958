#define BOOST_TEST_MODULE run_checkpoint_file
#include <boost/test/unit_test.hpp>

#include "run/checkpoint_file.hpp"
#include "run/crc32.hpp"
#include "run/timeseries.hpp"
#include "io/input_error.hpp"

using namespace dem2d;

BOOST_AUTO_TEST_CASE(crc32_check_value) {
  // the check value of CRC-32/ISO-HDLC (zlib, PNG)
  BOOST_TEST(crc32("123456789") == 0xCBF43926u);
  BOOST_TEST(crc32("") == 0u);
  // continued over pieces: the same as over the whole
  BOOST_TEST(crc32_update(crc32("1234"), "56789", 5) == 0xCBF43926u);
}

Checkpoint sample() {
  Checkpoint c;
  c.inputs = {{"scene.toml", 120, 0x12345678u}, {"discs.csv", 4000, 0x9abcdef0u}};
  c.progress = {42, 1000, 0xdeadbeefu, 1, {"state_t1.csv", "vtk/discs_000000010.vtp"}};
  c.simulation = std::string("simulation state \0 with a NUL", 29);
  return c;
}

BOOST_AUTO_TEST_CASE(a_checkpoint_reads_back_as_written) {
  const Checkpoint c = sample(), d = decode_checkpoint(encode_checkpoint(c), "checkpoint.bin");
  BOOST_TEST(d.inputs.size() == 2u);
  BOOST_TEST(d.inputs[1].path == "discs.csv");
  BOOST_TEST(d.inputs[1].same_content(c.inputs[1]));
  BOOST_TEST(d.progress.step == 42);
  BOOST_TEST(d.progress.series_bytes == 1000u);
  BOOST_TEST(d.progress.series_crc == 0xdeadbeefu);
  BOOST_TEST(d.progress.written == c.progress.written);
  BOOST_TEST(d.simulation == c.simulation);
}

BOOST_AUTO_TEST_CASE(every_flipped_byte_and_every_truncation_is_refused) {
  const std::string good = encode_checkpoint(sample());
  for (std::size_t k = 0; k < good.size(); ++k) {
    std::string bad = good;
    bad[k] = static_cast<char>(bad[k] ^ 0x01);
    BOOST_CHECK_THROW(decode_checkpoint(bad, "checkpoint.bin"), InputError);
    BOOST_CHECK_THROW(decode_checkpoint(good.substr(0, k), "checkpoint.bin"), InputError);
  }
}

BOOST_AUTO_TEST_CASE(a_changed_input_is_named) {
  const std::vector<InputHash> then = sample().inputs;
  std::vector<InputHash> now = then;
  BOOST_TEST(inputs_changed(then, now).empty());
  now[1].bytes = 3900;
  BOOST_TEST(inputs_changed(then, now).find("discs.csv changed") != std::string::npos);
  now.pop_back();
  BOOST_TEST(inputs_changed(then, now).find("no longer reads discs.csv") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(header_and_row_come_from_one_list) {
  Columns c;
  c.push_back({{"a", "b"}, [](std::vector<std::string>& v) { v.push_back("1"); v.push_back("2"); }});
  c.push_back({{"c"}, [](std::vector<std::string>& v) { v.push_back(g12(0.5)); }});
  BOOST_TEST(header_line(c) == "a,b,c\n");
  BOOST_TEST(row_line(c) == "1,2,0.5\n");
  c.push_back({{"d", "e"}, [](std::vector<std::string>& v) { v.push_back("only one"); }});
  BOOST_CHECK_THROW(row_line(c), std::logic_error);
}
