#include "render/field_series.hpp"

#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLStructuredGridWriter.h>

#include "gustwb/error.hpp"
#include "io/atomic_file.hpp"
#include "parallel/ranks.hpp"

namespace gustwb::render {

namespace {

// Binary appended data, zlib-compressed, into a string (written atomically by the caller).
template <class Writer>
std::string xmlBytes(vtkDataObject* data) {
  vtkNew<Writer> writer;
  writer->SetInputData(data);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  writer->WriteToOutputStringOn();
  if (writer->Write() != 1) throw Error("VTK could not serialise a field output");
  return writer->GetOutputString();
}

std::string xmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string safeName(const std::string& name) {
  std::string out;
  for (char c : name)
    out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ? c : '_';
  return out.empty() ? std::string("block") : out;
}

std::vector<PvdEntry> kept(const std::filesystem::path& pvd,
                           std::optional<long long> resume_after) {
  std::vector<PvdEntry> out;
  if (!resume_after || !std::filesystem::exists(pvd)) return out;
  for (const PvdEntry& e : readPvd(pvd)) {
    const auto step = stepOfFieldFile(e.file);
    if (step && *step <= *resume_after) out.push_back(e);
  }
  return out;
}

}  // namespace

std::vector<PvdEntry> readPvd(const std::filesystem::path& pvd) {
  std::ifstream in(pvd);
  if (!in) throw Error(fmt::format("{}: cannot open the series", pvd.string()));
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  if (s.find("type=\"Collection\"") == std::string::npos)
    throw Error(
        fmt::format("{}: expected a VTK Collection (.pvd), found another file", pvd.string()));
  std::vector<PvdEntry> out;
  static const std::regex kDataSet(R"re(<DataSet\s+timestep="([^"]*)"[^>]*\sfile="([^"]*)")re");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), kDataSet); it != std::sregex_iterator();
       ++it)
    out.push_back({std::stod((*it)[1].str()), (*it)[2].str()});
  return out;
}

void writePvd(const std::filesystem::path& pvd, const std::vector<PvdEntry>& entries) {
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const PvdEntry& e : entries)
    xml += fmt::format("    <DataSet timestep=\"{:.12g}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                       e.time, xmlEscape(e.file));
  xml += "  </Collection>\n</VTKFile>\n";
  io::writeFileAtomically(pvd, xml, "the time series");
}

std::optional<long long> stepOfFieldFile(const std::string& file) {
  static const std::regex kStep(R"(_(\d+)\.(vtm|vtp|vts)$)");
  std::smatch m;
  if (!std::regex_search(file, m, kStep)) return std::nullopt;
  return std::stoll(m[1].str());
}

FieldSeries::FieldSeries(const std::filesystem::path& folder, std::optional<long long> resume_after,
                         const parallel::Ranks& ranks)
    : folder_(folder),
      ranks_(&ranks),
      volume_(kept(folder / "volume.pvd", resume_after)),
      wall_(kept(folder / "wall.pvd", resume_after)) {
  std::filesystem::create_directories(folder_);
}

std::vector<std::filesystem::path> FieldSeries::write(const FieldSnapshot& snapshot) {
  const std::string tag = fmt::format("{:06d}", snapshot.info.step);
  std::vector<std::filesystem::path> written;
  // The volume: one .vts a block, each from the rank that holds it, then (rank 0, once every
  // rank's are written) the .vtm that names them.
  const std::string pieces = "volume_" + tag;
  std::filesystem::create_directories(folder_ / pieces);
  const bool root = ranks_->rank() == 0;
  std::string vtm =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      "  <vtkMultiBlockDataSet>\n";
  for (unsigned b = 0; b < snapshot.volume->GetNumberOfBlocks(); ++b) {
    const char* name = snapshot.volume->HasMetaData(b)
                           ? snapshot.volume->GetMetaData(b)->Get(vtkCompositeDataSet::NAME())
                           : nullptr;
    const std::string block_name = name ? name : fmt::format("block{}", b + 1);
    const std::string file = pieces + "/" + safeName(block_name) + ".vts";
    if (vtkDataObject* block = snapshot.volume->GetBlock(b)) {
      io::writeFileAtomically(folder_ / file, xmlBytes<vtkXMLStructuredGridWriter>(block),
                              "a field output");
      written.push_back(folder_ / file);
    }
    vtm += fmt::format("    <DataSet index=\"{}\" name=\"{}\" file=\"{}\"/>\n", b,
                       xmlEscape(block_name), xmlEscape(file));
  }
  vtm += "  </vtkMultiBlockDataSet>\n</VTKFile>\n";
  ranks_->barrier();
  if (!root) return written;
  const std::string volume_file = pieces + ".vtm";
  io::writeFileAtomically(folder_ / volume_file, vtm, "a field output");
  written.push_back(folder_ / volume_file);
  const std::string wall_file = "wall_" + tag + ".vtp";
  io::writeFileAtomically(folder_ / wall_file, xmlBytes<vtkXMLPolyDataWriter>(snapshot.wall),
                          "a field output");
  written.push_back(folder_ / wall_file);

  // The series, without an earlier entry of the same step (a resumed run writes it again).
  auto add = [&](std::vector<PvdEntry>& series, const std::string& file, const char* pvd) {
    std::erase_if(series, [&](const PvdEntry& e) { return e.file == file; });
    series.push_back({snapshot.info.t_s, file});
    writePvd(folder_ / pvd, series);
  };
  add(volume_, volume_file, "volume.pvd");
  add(wall_, wall_file, "wall.pvd");
  return written;
}

}  // namespace gustwb::render
