#include "mpsRunOutput.h"

#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "mpsParticlePolyData.h"

namespace fs = std::filesystem;

namespace {
void rename_into_place(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec) throw std::runtime_error("cannot write " + to.string() + ": " + ec.message());
}
}  // namespace

mpsRunOutput::mpsRunOutput(const std::string& directory, const std::vector<std::string>& probe_columns)
    : Folder(directory) {
  std::error_code ec;
  fs::create_directories(this->Folder, ec);
  if (ec || !fs::is_directory(this->Folder)) {
    throw std::runtime_error("cannot create the output folder " + this->Folder + ": " + ec.message());
  }
  for (const auto& entry : fs::directory_iterator(this->Folder)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("particles_", 0) == 0 && entry.path().extension() == ".vtp") fs::remove(entry.path(), ec);
  }
  const fs::path probes = fs::path(this->Folder) / "probes.csv";
  this->Probes.open(probes, std::ios::trunc);
  if (!this->Probes) throw std::runtime_error("cannot write " + probes.string());
  this->Probes << "time";
  for (const auto& c : probe_columns) this->Probes << "," << c;
  this->Probes << "\n";
  this->Probes.flush();
}

void mpsRunOutput::WriteFrame(const mps::Particles& particles, double time) {
  std::ostringstream name;
  name << "particles_" << std::setw(6) << std::setfill('0') << this->Frames.size() << ".vtp";
  const fs::path target = fs::path(this->Folder) / name.str();
  const fs::path temporary = fs::path(this->Folder) / ("." + name.str() + ".tmp");
  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  writer->SetInputData(mpsParticlePolyData(particles));
  writer->SetFileName(temporary.c_str());
  writer->SetDataModeToAppended();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1) throw std::runtime_error("cannot write " + target.string() + " (disk full?)");
  rename_into_place(temporary, target);
  this->Frames.emplace_back(time, name.str());
  this->WriteIndex();
}

void mpsRunOutput::WriteIndex() const {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  xml << std::setprecision(17);
  for (const auto& [time, file] : this->Frames) {
    xml << "    <DataSet timestep=\"" << time << "\" part=\"0\" file=\"" << file << "\"/>\n";
  }
  xml << "  </Collection>\n</VTKFile>\n";
  this->WriteText("particles.pvd", xml.str());
}

void mpsRunOutput::WriteProbes(double time, const std::vector<double>& values) {
  // One whole line per write, flushed: after a kill the file ends at a complete row.
  std::ostringstream line;
  line << std::setprecision(17) << time;
  for (double v : values) line << "," << v;
  line << "\n";
  this->Probes << line.str();
  this->Probes.flush();
  if (!this->Probes) throw std::runtime_error("cannot write " + this->Folder + "/probes.csv (disk full?)");
}

void mpsRunOutput::WriteText(const std::string& name, const std::string& content) const {
  const fs::path target = fs::path(this->Folder) / name;
  const fs::path temporary = fs::path(this->Folder) / ("." + name + ".tmp");
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << content;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + target.string() + " (disk full?)");
  }
  rename_into_place(temporary, target);
}
