// DOE CSV (flail doe ... FILE.csv): doe::parse_csv and every column read as numbers.
#include "flail/doe/csv.hpp"
#include "flail/doe/error.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return flail::fuzz::refuse_only<flail::doe::InputError>(data, size, [](const std::string& text) {
    const flail::doe::CsvTable table = flail::doe::parse_csv(text, "<fuzz>");
    for (const std::string& column : table.header) {
      try {
        (void)table.numeric_column(column);
      } catch (const flail::doe::InputError&) {}
    }
  });
}
