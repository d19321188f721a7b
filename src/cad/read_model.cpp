// A CAD file through OpenCASCADE's reader for its format: the shape, the file's length unit, the names of its faces
// and solids (STEP).
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Reader.hxx>
#include <StepRepr_RepresentationItem.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <Transfer_TransientProcess.hxx>
#include <XSControl_TransferReader.hxx>
#include <XSControl_WorkSession.hxx>
#include <cctype>
#include <filesystem>
#include <mutex>

#include "cad/internal.hpp"
#include "hexdom/error.hpp"

namespace hexdom::cad {

namespace {

// OpenCASCADE prints its messages on standard output; hexdom's output is its own (one line per error).
void silence_opencascade() {
  static std::once_flag once;
  std::call_once(once, [] {
    const Handle(Message_Messenger)& messenger = Message::DefaultMessenger();
    messenger->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  });
}

[[noreturn]] void unreadable(const std::string& path, const std::string& what) {
  throw Error(ExitCode::unreadable_input, path + ": " + what);
}

// A STEP name worth keeping: not empty, not the "NONE" or "" that exporters write for none.
bool meaningful(const Handle(TCollection_HAsciiString) & name) {
  if (name.IsNull() || name->Length() == 0) return false;
  const std::string s = name->ToCString();
  return s != "NONE" && s != "none" && s.find_first_not_of(' ') != std::string::npos;
}

// The STEP entity each face and solid was made from, and its name when it has one.
void step_names(const STEPControl_Reader& reader, Model& m) {
  const Handle(XSControl_TransferReader) transfer = reader.WS()->TransferReader();
  if (transfer.IsNull()) return;
  for (const TopAbs_ShapeEnum kind : {TopAbs_FACE, TopAbs_SOLID})
    for (TopExp_Explorer e(m.shape, kind); e.More(); e.Next()) {
      const Handle(Standard_Transient) entity = transfer->EntityFromShapeResult(e.Current(), 1);
      const Handle(StepRepr_RepresentationItem) item = Handle(StepRepr_RepresentationItem)::DownCast(entity);
      if (!item.IsNull() && meaningful(item->Name())) m.named.emplace_back(e.Current(), item->Name()->ToCString());
    }
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// OpenCASCADE's name (xstep.cascade.unit) of a STEP length unit, none for one it does not have.
const char* cascade_unit(const std::string& unit) {
  static const std::pair<const char*, const char*> units[] = {
      {"millimetre", "MM"}, {"millimeter", "MM"}, {"mm", "MM"},         {"metre", "M"},   {"meter", "M"},
      {"m", "M"},           {"centimetre", "CM"}, {"centimeter", "CM"}, {"cm", "CM"},     {"kilometre", "KM"},
      {"kilometer", "KM"},  {"km", "KM"},         {"micrometre", "UM"}, {"micron", "UM"}, {"inch", "INCH"},
      {"in", "INCH"},       {"foot", "FT"},       {"ft", "FT"},         {"mile", "MI"},   {"mil", "MIL"},
      {"microinch", "UIN"}};
  for (const auto& [name, key] : units)
    if (unit == name) return key;
  return nullptr;
}

void read_step(const std::string& path, Model& m) {
  STEPControl_Reader reader;
  if (reader.ReadFile(path.c_str()) != IFSelect_RetDone) unreadable(path, "not a STEP file OpenCASCADE can read");
  TColStd_SequenceOfAsciiString lengths, angles, solid_angles;
  reader.FileUnits(lengths, angles, solid_angles);
  // Coordinates in the file's unit, not converted to OpenCASCADE's millimetres, when OpenCASCADE knows it.
  Interface_Static::SetCVal("xstep.cascade.unit", "MM");
  m.info.unit = "millimetre";
  if (lengths.Length() > 0) {
    const std::string unit = lower(lengths.First().ToCString());
    const char* key = cascade_unit(unit);
    if (key && Interface_Static::SetCVal("xstep.cascade.unit", key)) m.info.unit = unit;
  }
  if (reader.TransferRoots() == 0) unreadable(path, "a STEP file with no shape in it");
  m.shape = reader.OneShape();
  step_names(reader, m);
}

void read_iges(const std::string& path, Model& m) {
  IGESControl_Reader reader;
  if (reader.ReadFile(path.c_str()) != IFSelect_RetDone) unreadable(path, "not an IGES file OpenCASCADE can read");
  const Handle(IGESData_IGESModel) model = reader.IGESModel();
  if (!model.IsNull()) {
    const Handle(TCollection_HAsciiString) unit = model->GlobalSection().UnitName();
    if (!unit.IsNull()) m.info.unit = unit->ToCString();
  }
  if (reader.TransferRoots() == 0) unreadable(path, "an IGES file with no shape in it");
  m.shape = reader.OneShape();
}

void read_brep(const std::string& path, Model& m) {
  BRep_Builder builder;
  if (!BRepTools::Read(m.shape, path.c_str(), builder)) unreadable(path, "not a BREP file OpenCASCADE can read");
}

}  // namespace

Model read_model(const std::string& path, CadFormat format) {
  silence_opencascade();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) unreadable(path, "cannot open");
  if (std::filesystem::file_size(path, ec) == 0) unreadable(path, "an empty file");
  Model m;
  try {
    switch (format) {
      case CadFormat::step:
        m.info.format = "STEP";
        read_step(path, m);
        break;
      case CadFormat::iges:
        m.info.format = "IGES";
        read_iges(path, m);
        break;
      case CadFormat::brep:
        m.info.format = "BREP";
        read_brep(path, m);
        break;
    }
  } catch (const Standard_Failure& e) {
    unreadable(path, std::string("OpenCASCADE could not read it (") + e.GetMessageString() + ")");
  }
  if (m.shape.IsNull()) unreadable(path, "holds no shape");
  return m;
}

}  // namespace hexdom::cad
