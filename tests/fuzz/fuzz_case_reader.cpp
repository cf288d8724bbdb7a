// libFuzzer target of the case reader (issue 8): any bytes as a case file, through the parse,
// the checks of every field and the run limits. InputError is the expected answer to bad
// bytes; anything else (another exception, a sanitizer report, a crash) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/case_reader.hpp"
#include "io/run_limits.hpp"
#include "model/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const nlohmann::json document = mps::parse_case_text(text, "fuzz.json");
    const mps::CaseSpec spec = mps::parse_case(document, "/fuzz/case.json");
    mps::check_run_limits(spec, "fuzz.json");
  } catch (const mps::InputError&) {
  }
  return 0;
}
