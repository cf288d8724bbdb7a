// Writes the plugin's server-manager XML: MPSFilters.xml with its @MPS_MODEL_CHOICES@ line replaced
// by one drop-down per catalogue category (mps::catalogue(), where the categories are listed once),
// offering (case) and the category's names and calling vtkMPSSimulation::SetChoice(category, name).
// The build runs it, so a category or a model added to the catalogue shows in ParaView.
//
//     mps_model_choice_properties TEMPLATE OUTPUT
#include <cctype>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "mpsSimulationSettings.h"
#include "stepping/catalogue.hpp"

namespace {

constexpr const char* kPlaceholder = "@MPS_MODEL_CHOICES@";

// free_surface -> FreeSurface: the property's name, as pvpython scripts set it (Kernel="lee").
std::string property_name(const std::string& category) {
  std::string name;
  bool word_start = true;
  for (const char c : category) {
    if (c == '_') {
      word_start = true;
      continue;
    }
    name += word_start ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    word_start = false;
  }
  return name;
}

// initial_string: ParaView passes the category before the chosen name (SetChoice(category, name)).
void write_drop_down(std::ostream& xml, const mps::CatalogueCategory& category, const std::string& indent) {
  xml << indent << "<StringVectorProperty name=\"" << property_name(category.name) << "\" command=\"SetChoice\""
      << " initial_string=\"" << category.name << "\" number_of_elements=\"1\" default_values=\""
      << mpsKeepCaseChoice << "\">\n";
  xml << indent << "  <StringListDomain name=\"list\">\n";
  xml << indent << "    <String value=\"" << mpsKeepCaseChoice << "\"/>\n";
  for (const auto& entry : category.entries) xml << indent << "    <String value=\"" << entry.name << "\"/>\n";
  xml << indent << "  </StringListDomain>\n";
  xml << indent << "  <Documentation>" << category.key
      << ": a catalogue name (mps list); (case) keeps the case's choice.</Documentation>\n";
  xml << indent << "</StringVectorProperty>\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: mps_model_choice_properties TEMPLATE OUTPUT\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  std::ostringstream xml;
  int placeholders = 0;
  for (std::string line; std::getline(in, line);) {
    const auto at = line.find("<!-- " + std::string(kPlaceholder));
    if (at == std::string::npos) {
      xml << line << '\n';
      continue;
    }
    for (const auto& category : mps::catalogue()) write_drop_down(xml, category, line.substr(0, at));
    ++placeholders;
  }
  if (!in.eof() || placeholders != 1) {
    std::cerr << argv[1] << ": unreadable, or not one line starting '<!-- " << kPlaceholder << "'\n";
    return 1;
  }
  std::ofstream out(argv[2]);
  out << xml.str();
  if (!out) {
    std::cerr << argv[2] << ": cannot be written\n";
    return 1;
  }
  return 0;
}
