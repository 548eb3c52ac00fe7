// libFuzzer target: io::CsvTable::parse on arbitrary bytes, then every column read as numbers
// and as text. A table or an InputError are the only acceptable answers; a table's columns
// all have rows() cells.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "io/csv.hpp"
#include "io/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const biped9::io::CsvTable table = biped9::io::CsvTable::parse(text, "fuzz.csv");
    for (const std::string& column : table.columns()) {
      if (table.text(column).size() != table.rows()) std::abort();
      try {
        if (table.numbers(column).size() != table.rows()) std::abort();
      } catch (const biped9::InputError&) {
      }
    }
  } catch (const biped9::InputError&) {
  }
  return 0;
}
