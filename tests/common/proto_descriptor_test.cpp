// Checks the generated descriptor pool against the tables of common/proto/PROTOCOLS.md: every
// documented message and enum exists with exactly the documented fields, numbers, labels, types,
// names, defaults, options, reserved numbers and enum values, in the documented order.
#include <gtest/gtest.h>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/descriptor.pb.h>

#include <cstddef>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "grSim_Packet.pb.h"
#include "grSim_Robotstatus.pb.h"
#include "messages_robocup_ssl_wrapper.pb.h"
#include "messages_robocup_ssl_wrapper_tracked.pb.h"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_simulation_custom_erforce_realism.pb.h"
#include "ssl_simulation_custom_erforce_robot_spec.pb.h"
#include "ssl_simulation_error.pb.h"
#include "ssl_simulation_synchronous.pb.h"

namespace {

namespace pb = google::protobuf;

constexpr std::string_view kDocPath = SUSANO_SOURCE_DIR "/common/proto/PROTOCOLS.md";
// The doc documents more than a hundred messages and enums; far fewer means the parser broke.
constexpr std::size_t kMinDocumentedTypes = 100;
constexpr std::string_view kSimulationPackage = "sslsim";

// One table of the doc: "**message `X`**" or "**enum `X`**" followed by its rows.
struct DocType {
  std::string kind;  // "message" or "enum"
  std::string name;  // as written, nested names with dots: "Referee.TeamInfo"
  std::string file;  // the .proto file the doc puts it in (basename)
  int line = 0;      // line of the heading in the doc, for failure messages
  std::vector<std::vector<std::string>> rows;  // cells, backticks removed
};

struct Doc {
  std::vector<DocType> types;
  std::map<std::string, std::vector<std::string>> imports;  // file -> "Imports ..." list
};

std::string trim(std::string_view text) {
  const auto begin = text.find_first_not_of(" \t");
  if (begin == std::string_view::npos) return {};
  const auto end = text.find_last_not_of(" \t\r");
  return std::string(text.substr(begin, end - begin + 1));
}

std::string basename(std::string_view path) {
  const auto slash = path.rfind('/');
  return std::string(slash == std::string_view::npos ? path : path.substr(slash + 1));
}

// All `...proto` tokens of a line, in order.
std::vector<std::string> proto_tokens(std::string_view line) {
  std::vector<std::string> tokens;
  std::size_t pos = 0;
  while ((pos = line.find('`', pos)) != std::string_view::npos) {
    const auto end = line.find('`', pos + 1);
    if (end == std::string_view::npos) break;
    const std::string_view token = line.substr(pos + 1, end - pos - 1);
    if (token.ends_with(".proto")) tokens.emplace_back(token);
    pos = end + 1;
  }
  return tokens;
}

std::vector<std::string> table_cells(std::string_view line) {
  std::vector<std::string> cells;
  std::string cell;
  std::string_view body = line.substr(1);  // after the leading '|'
  for (const char c : body) {
    if (c == '|') {
      std::string value = trim(cell);
      std::erase(value, '`');
      cells.push_back(value);
      cell.clear();
    } else {
      cell += c;
    }
  }
  return cells;
}

// Parses the doc: which file each table belongs to comes from the nearest heading or paragraph
// that starts with a `file.proto` name (section 2.4 names its two files in paragraphs).
Doc parse_doc(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot open " << path;
  Doc doc;
  std::string file;
  std::string line;
  int line_number = 0;
  DocType* table = nullptr;
  bool in_rows = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (table != nullptr && line.starts_with("|")) {
      // Header row, then the |---| separator, then data rows.
      if (!in_rows) {
        if (line.starts_with("|---")) in_rows = true;
        continue;
      }
      table->rows.push_back(table_cells(line));
      continue;
    }
    if (in_rows) table = nullptr;  // the table ended
    in_rows = false;
    if (line.starts_with("#")) {
      const auto tokens = proto_tokens(line);
      file = tokens.empty() ? std::string() : basename(tokens.front());
      table = nullptr;
    } else if (line.starts_with("`") && !proto_tokens(line).empty() &&
               line.find('`', 1) == proto_tokens(line).front().size() + 1) {
      file = basename(proto_tokens(line).front());
    } else if (line.starts_with("Imports ")) {
      // Only the first sentence lists imports; later ones may mention other files.
      const std::string sentence = line.substr(0, line.find(". "));
      doc.imports[file];  // an entry even when the imports are described in words
      for (const auto& token : proto_tokens(sentence)) doc.imports[file].push_back(token);
    } else if (line.starts_with("**message `") || line.starts_with("**enum `")) {
      const auto open = line.find('`');
      const auto close = line.find('`', open + 1);
      DocType type;
      type.kind = line.substr(2, open - 3);
      type.name = line.substr(open + 1, close - open - 1);
      type.file = file;
      type.line = line_number;
      doc.types.push_back(type);
      table = &doc.types.back();
    }
  }
  return doc;
}

const Doc& doc() {
  static const Doc parsed = parse_doc(std::string(kDocPath));
  return parsed;
}

// Where the doc's file names differ from ours. The simulation protocol imports its own older
// copies of the vision files; we use the current SSL-Vision files instead (PROTOCOLS.md 1.8 says
// they are a wire-compatible superset), so one SSL_DetectionFrame exists in the pool.
std::string our_file(const std::string& doc_file) {
  static const std::map<std::string, std::string> kRenamed = {
      {"ssl_vision_detection.proto", "messages_robocup_ssl_detection.proto"},
      {"ssl_vision_geometry.proto", "messages_robocup_ssl_geometry.proto"},
  };
  const auto it = kRenamed.find(doc_file);
  return it == kRenamed.end() ? doc_file : it->second;
}

// The simulation protocol (and its ER-Force extensions) is in package sslsim; everything else has
// no package, as upstream.
std::string package_of(const std::string& file) {
  return file.starts_with("ssl_simulation_") ? std::string(kSimulationPackage) : std::string();
}

std::string qualified(const std::string& package, const std::string& name) {
  return package.empty() ? name : package + "." + name;
}

const pb::DescriptorPool& pool() {
  return *pb::DescriptorPool::generated_pool();
}

// Resolves a type name as protoc does: innermost scope first, then outwards.
const void* resolve(const std::string& scope, const std::string& name) {
  std::string prefix = scope;
  while (true) {
    const std::string candidate = prefix.empty() ? name : prefix + "." + name;
    if (const auto* message = pool().FindMessageTypeByName(candidate)) return message;
    if (const auto* enumeration = pool().FindEnumTypeByName(candidate)) return enumeration;
    if (prefix.empty()) return nullptr;
    const auto dot = prefix.rfind('.');
    prefix = dot == std::string::npos ? std::string() : prefix.substr(0, dot);
  }
}

// The scalar type names of the doc, spelled as FieldDescriptor::TypeName spells them.
const std::set<std::string> kScalarTypes = {"double",   "float",    "int32",  "int64",   "uint32",
                                            "uint64",   "sint32",   "sint64", "fixed32", "fixed64",
                                            "sfixed32", "sfixed64", "bool",   "string",  "bytes"};

pb::FieldDescriptor::Label label_of(const std::string& label) {
  if (label == "required") return pb::FieldDescriptor::LABEL_REQUIRED;
  if (label == "repeated") return pb::FieldDescriptor::LABEL_REPEATED;
  return pb::FieldDescriptor::LABEL_OPTIONAL;  // "optional" and "(oneof X)"
}

// Checks one "key=value" entry of the Default/options column and returns its key.
std::string check_option(const pb::FieldDescriptor& field, const std::string& option) {
  const auto equals = option.find('=');
  const std::string key = trim(option.substr(0, equals));
  const std::string value = equals == std::string::npos ? "" : trim(option.substr(equals + 1));
  if (key == "default") {
    EXPECT_TRUE(field.has_default_value());
    switch (field.cpp_type()) {
      case pb::FieldDescriptor::CPPTYPE_FLOAT:
        // protoc parses the literal as a double and narrows it, as here.
        EXPECT_EQ(field.default_value_float(), static_cast<float>(std::stod(value)));
        break;
      case pb::FieldDescriptor::CPPTYPE_BOOL:
        EXPECT_EQ(field.default_value_bool() ? "true" : "false", value);
        break;
      case pb::FieldDescriptor::CPPTYPE_ENUM:
        EXPECT_EQ(field.default_value_enum()->name(), value);
        break;
      default:
        ADD_FAILURE() << "no check for a default of type " << field.type_name();
    }
  } else if (key == "packed") {
    EXPECT_EQ(value, "true");
    EXPECT_TRUE(field.options().has_packed() && field.options().packed());
  } else if (key == "deprecated") {
    EXPECT_EQ(value, "true");
    EXPECT_TRUE(field.options().deprecated());
  } else {
    ADD_FAILURE() << "unknown option '" << option << "' in the doc";
  }
  return key;
}

void check_field(const pb::Descriptor& message, const pb::FieldDescriptor& field,
                 const std::vector<std::string>& row) {
  // Columns: # | Label | Type | Field | Default/options | Unit (the unit is documentation only).
  const int number = std::stoi(row.at(0));
  const std::string& label = row.at(1);
  const std::string& type = row.at(2);
  const std::string& name = row.at(3);
  const std::string& options = row.at(4);
  SCOPED_TRACE("field " + name + " = " + row.at(0));
  EXPECT_EQ(field.number(), number);
  EXPECT_EQ(field.name(), name);
  EXPECT_EQ(field.label(), label_of(label));
  if (label.starts_with("(oneof ")) {
    const std::string oneof = label.substr(7, label.size() - 8);
    ASSERT_NE(field.real_containing_oneof(), nullptr);
    EXPECT_EQ(field.real_containing_oneof()->name(), oneof);
  } else {
    EXPECT_EQ(field.real_containing_oneof(), nullptr);
  }
  if (kScalarTypes.contains(type)) {
    EXPECT_EQ(pb::FieldDescriptor::TypeName(field.type()), type);
  } else {
    ASSERT_TRUE(field.type() == pb::FieldDescriptor::TYPE_MESSAGE ||
                field.type() == pb::FieldDescriptor::TYPE_ENUM)
        << "doc type " << type << ", field has " << field.type_name();
    const void* expected = resolve(message.full_name(), type);
    const void* actual = field.type() == pb::FieldDescriptor::TYPE_MESSAGE
                             ? static_cast<const void*>(field.message_type())
                             : static_cast<const void*>(field.enum_type());
    EXPECT_NE(expected, nullptr) << "doc type " << type << " does not resolve";
    EXPECT_EQ(actual, expected) << "doc type " << type << ", field has "
                                << (field.message_type() != nullptr
                                        ? field.message_type()->full_name()
                                        : field.enum_type()->full_name());
  }
  std::set<std::string> keys;
  std::stringstream list(options);
  for (std::string option; std::getline(list, option, ',');) {
    if (!trim(option).empty()) keys.insert(check_option(field, trim(option)));
  }
  if (!keys.contains("default")) {
    EXPECT_FALSE(field.has_default_value());
  }
  if (!keys.contains("packed")) {
    EXPECT_FALSE(field.options().has_packed());
  }
  if (!keys.contains("deprecated")) {
    EXPECT_FALSE(field.options().deprecated());
  }
}

// Fields in declaration order; reserved rows are numbers that must be reserved, and nothing else
// (numbers the doc calls unused, like RobotSpecs 5, 6, 11, 12, are neither declared nor reserved).
// A reserved row's other columns are ignored (Referee 11 has "deprecated = true" in its Unit
// column: upstream keeps it as a comment, a reserved number cannot carry options).
void check_message(const DocType& type, const pb::Descriptor& message) {
  std::vector<const std::vector<std::string>*> fields;
  std::vector<int> reserved;
  for (const auto& row : type.rows) {
    ASSERT_GE(row.size(), 5U) << "short row";
    if (row.at(1) == "reserved") {
      reserved.push_back(std::stoi(row.at(0)));
    } else {
      fields.push_back(&row);
    }
  }
  for (const auto* row : fields) {
    const pb::FieldDescriptor* field = message.FindFieldByNumber(std::stoi(row->at(0)));
    if (field == nullptr) {
      ADD_FAILURE() << "no field " << row->at(3) << " = " << row->at(0);
      continue;
    }
    check_field(message, *field, *row);
  }
  // No extra fields, and the declaration order is the doc's.
  ASSERT_EQ(message.field_count(), static_cast<int>(fields.size()));
  for (int i = 0; i < message.field_count(); ++i) {
    EXPECT_EQ(message.field(i)->number(), std::stoi(fields[i]->at(0)))
        << "declaration " << i << " is " << message.field(i)->name();
  }
  ASSERT_EQ(message.reserved_range_count(), static_cast<int>(reserved.size()));
  for (int i = 0; i < message.reserved_range_count(); ++i) {
    EXPECT_EQ(message.reserved_range(i)->start, reserved[i]);
    EXPECT_EQ(message.reserved_range(i)->end, reserved[i] + 1);  // end is exclusive
  }
  EXPECT_EQ(message.reserved_name_count(), 0);
  EXPECT_EQ(message.extension_range_count(), 0);
}

// Enum values in declaration order: Value | Number | Options | Unit.
void check_enum(const DocType& type, const pb::EnumDescriptor& enumeration) {
  ASSERT_EQ(enumeration.value_count(), static_cast<int>(type.rows.size()));
  for (int i = 0; i < enumeration.value_count(); ++i) {
    const auto& row = type.rows[i];
    ASSERT_GE(row.size(), 3U);
    const pb::EnumValueDescriptor& value = *enumeration.value(i);
    EXPECT_EQ(value.name(), row.at(0));
    EXPECT_EQ(value.number(), std::stoi(row.at(1))) << value.name();
    EXPECT_EQ(value.options().deprecated(), row.at(2) == "deprecated=true") << value.name();
    EXPECT_TRUE(row.at(2).empty() || row.at(2) == "deprecated=true") << row.at(2);
  }
}

// Section 2.4 documents the ssl-vision variant of the tracked-vision file, which defines Vector2,
// Vector3, TeamColor and RobotId itself. We build the ssl-game-controller variant (see
// messages_robocup_ssl_detection_tracked.proto): these four come from ssl_gc_geometry.proto and
// ssl_gc_common.proto, so each symbol exists once in the pool. Checked here for wire equality.
constexpr std::string_view kTrackedFile = "messages_robocup_ssl_detection_tracked.proto";

bool is_tracked_substitute(const DocType& type) {
  return type.file == kTrackedFile && (type.name == "TeamColor" || type.name == "RobotId" ||
                                       type.name == "Vector2" || type.name == "Vector3");
}

// TeamColor {TEAM_COLOR_X = n} must have the numbers of Team {X = n}.
void check_team_color_as_team(const DocType& type) {
  EXPECT_EQ(pool().FindEnumTypeByName("TeamColor"), nullptr) << "defined twice?";
  const pb::EnumDescriptor* team = pool().FindEnumTypeByName("Team");
  ASSERT_NE(team, nullptr);
  ASSERT_EQ(team->value_count(), static_cast<int>(type.rows.size()));
  constexpr std::string_view kPrefix = "TEAM_COLOR_";
  for (const auto& row : type.rows) {
    ASSERT_TRUE(row.at(0).starts_with(kPrefix)) << row.at(0);
    const pb::EnumValueDescriptor* value = team->FindValueByName(row.at(0).substr(kPrefix.size()));
    ASSERT_NE(value, nullptr) << row.at(0);
    EXPECT_EQ(value->number(), std::stoi(row.at(1))) << row.at(0);
  }
}

// The ssl-vision RobotId {required uint32 id = 1; required TeamColor team_color = 2} against the
// game controller's {optional uint32 id = 1; optional Team team = 2}: same numbers and wire types;
// labels and the second name differ (see the .proto file's comment).
void check_robot_id_wire_compatible(const DocType& type) {
  const pb::Descriptor* robot_id = pool().FindMessageTypeByName("RobotId");
  ASSERT_NE(robot_id, nullptr);
  EXPECT_EQ(robot_id->file()->name(), "ssl_gc_common.proto");
  ASSERT_EQ(robot_id->field_count(), static_cast<int>(type.rows.size()));
  for (const auto& row : type.rows) {
    const pb::FieldDescriptor* field = robot_id->FindFieldByNumber(std::stoi(row.at(0)));
    ASSERT_NE(field, nullptr) << row.at(3);
    EXPECT_EQ(field->label(), pb::FieldDescriptor::LABEL_OPTIONAL);
    if (row.at(2) == "TeamColor") {
      EXPECT_EQ(field->type(), pb::FieldDescriptor::TYPE_ENUM);
      EXPECT_EQ(field->enum_type()->full_name(), "Team");
    } else {
      EXPECT_EQ(pb::FieldDescriptor::TypeName(field->type()), row.at(2));
      EXPECT_EQ(field->name(), row.at(3));
    }
  }
}

// Forces every generated file into the binary: a static library's object files are linked only
// when referenced, and a file that is not linked is missing from the generated pool.
std::vector<const pb::FileDescriptor*> our_files() {
  return {
      SSL_DetectionFrame::descriptor()->file(),
      SSL_GeometryData::descriptor()->file(),
      SSL_WrapperPacket::descriptor()->file(),
      TrackedFrame::descriptor()->file(),
      TrackerWrapperPacket::descriptor()->file(),
      RobotId::descriptor()->file(),
      Vector2::descriptor()->file(),
      GameEvent::descriptor()->file(),
      Referee::descriptor()->file(),
      sslsim::RobotControl::descriptor()->file(),
      sslsim::RobotControlResponse::descriptor()->file(),
      sslsim::SimulatorConfig::descriptor()->file(),
      sslsim::SimulatorCommand::descriptor()->file(),
      sslsim::SimulatorError::descriptor()->file(),
      sslsim::SimulationSyncRequest::descriptor()->file(),
      sslsim::RobotSpecErForce::descriptor()->file(),
      sslsim::RealismConfigErForce::descriptor()->file(),
      grSim_Packet::descriptor()->file(),
      grSim_Commands::descriptor()->file(),
      grSim_Replacement::descriptor()->file(),
      Robots_Status::descriptor()->file(),
  };
}

TEST(ProtoDescriptor, DocIsParsed) {
  ASSERT_FALSE(our_files().empty());
  EXPECT_GE(doc().types.size(), kMinDocumentedTypes);
  for (const DocType& type : doc().types) {
    EXPECT_FALSE(type.file.empty())
        << "doc line " << type.line << ": " << type.name << " has no .proto file";
    EXPECT_FALSE(type.rows.empty()) << "doc line " << type.line << ": " << type.name;
  }
}

TEST(ProtoDescriptor, EveryDocumentedTypeMatchesThePool) {
  ASSERT_FALSE(our_files().empty());
  for (const DocType& type : doc().types) {
    SCOPED_TRACE("doc line " + std::to_string(type.line) + ": " + type.kind + " " + type.name +
                 " in " + type.file);
    if (type.file == kTrackedFile && type.name == "TeamColor") {
      check_team_color_as_team(type);
      continue;
    }
    if (type.file == kTrackedFile && type.name == "RobotId") {
      check_robot_id_wire_compatible(type);
      continue;
    }
    // Vector2 and Vector3 of the tracked file are the game controller's (identical tables).
    const std::string file =
        is_tracked_substitute(type) ? "ssl_gc_geometry.proto" : our_file(type.file);
    const std::string full_name = qualified(package_of(file), type.name);
    if (type.kind == "message") {
      const pb::Descriptor* message = pool().FindMessageTypeByName(full_name);
      ASSERT_NE(message, nullptr) << full_name << " is not in the pool";
      EXPECT_EQ(message->file()->name(), file);
      EXPECT_EQ(message->file()->package(), package_of(file));
      check_message(type, *message);
    } else {
      ASSERT_EQ(type.kind, "enum");
      const pb::EnumDescriptor* enumeration = pool().FindEnumTypeByName(full_name);
      ASSERT_NE(enumeration, nullptr) << full_name << " is not in the pool";
      EXPECT_EQ(enumeration->file()->name(), file);
      check_enum(type, *enumeration);
    }
  }
}

void collect(const pb::Descriptor& message, std::set<std::string>& names) {
  names.insert(message.full_name());
  for (int i = 0; i < message.nested_type_count(); ++i) collect(*message.nested_type(i), names);
  for (int i = 0; i < message.enum_type_count(); ++i)
    names.insert(message.enum_type(i)->full_name());
}

// The reverse direction: nothing is defined that the doc does not document.
TEST(ProtoDescriptor, EveryDefinedTypeIsDocumented) {
  std::set<std::string> documented;
  for (const DocType& type : doc().types) {
    if (is_tracked_substitute(type)) continue;  // not defined by the tracked file
    documented.insert(qualified(package_of(our_file(type.file)), type.name));
  }
  for (const pb::FileDescriptor* file : our_files()) {
    SCOPED_TRACE(file->name());
    EXPECT_EQ(file->syntax(), pb::FileDescriptor::SYNTAX_PROTO2);
    EXPECT_EQ(file->package(), package_of(file->name()));
    std::set<std::string> defined;
    for (int i = 0; i < file->message_type_count(); ++i) collect(*file->message_type(i), defined);
    for (int i = 0; i < file->enum_type_count(); ++i)
      defined.insert(file->enum_type(i)->full_name());
    for (const std::string& name : defined) {
      EXPECT_TRUE(documented.contains(name)) << name << " is not in PROTOCOLS.md";
    }
  }
}

// Each "Imports ..." line of the doc names a dependency of that file (with section 1.8's older
// vision copies replaced by the current files, and upstream folders dropped: flat folder here).
TEST(ProtoDescriptor, DocumentedImportsAreDependencies) {
  ASSERT_FALSE(our_files().empty());
  ASSERT_FALSE(doc().imports.empty());
  for (const auto& [doc_file, imports] : doc().imports) {
    const pb::FileDescriptor* file = pool().FindFileByName(our_file(doc_file));
    ASSERT_NE(file, nullptr) << doc_file;
    std::set<std::string> dependencies;
    for (int i = 0; i < file->dependency_count(); ++i) {
      dependencies.insert(file->dependency(i)->name());
    }
    for (const std::string& import : imports) {
      const std::string expected =
          import.starts_with("google/protobuf/") ? import : our_file(basename(import));
      EXPECT_TRUE(dependencies.contains(expected)) << doc_file << " should import " << expected;
    }
  }
  // Section 2.1 says it in words: the wrapper "imports the detection and geometry files".
  ASSERT_TRUE(doc().imports.contains("messages_robocup_ssl_wrapper.proto"));
  const pb::FileDescriptor* wrapper = SSL_WrapperPacket::descriptor()->file();
  ASSERT_EQ(wrapper->dependency_count(), 2);
  EXPECT_EQ(wrapper->dependency(0), SSL_DetectionFrame::descriptor()->file());
  EXPECT_EQ(wrapper->dependency(1), SSL_GeometryData::descriptor()->file());
}

// Section 1.8: the simulation protocol's older vision copies are not built; its messages refer to
// the current SSL-Vision types, which have the newer fields.
TEST(ProtoDescriptor, SimulationProtocolUsesCurrentVisionFiles) {
  ASSERT_FALSE(our_files().empty());
  EXPECT_EQ(pool().FindFileByName("ssl_vision_detection.proto"), nullptr);
  EXPECT_EQ(pool().FindFileByName("ssl_vision_geometry.proto"), nullptr);
  const pb::Descriptor* config = sslsim::SimulatorConfig::descriptor();
  EXPECT_EQ(config->FindFieldByName("geometry")->message_type(), SSL_GeometryData::descriptor());
  const pb::Descriptor* sync = sslsim::SimulationSyncResponse::descriptor();
  EXPECT_EQ(sync->FindFieldByName("detection")->message_type(), SSL_DetectionFrame::descriptor());
  EXPECT_NE(SSL_DetectionFrame::descriptor()->FindFieldByNumber(8), nullptr);  // t_capture_camera
  for (int number = 10; number <= 17; ++number) {
    EXPECT_NE(SSL_GeometryFieldSize::descriptor()->FindFieldByNumber(number), nullptr) << number;
  }
}

// Section 1.10: we follow ssl-simulation-protocol HEAD, not grSim's bundled copy: custom is
// repeated (grSim: optional; one element has the same bytes either way) and by_force = 9 exists.
TEST(ProtoDescriptor, SimulationProtocolFollowsUpstreamHeadNotGrSimCopy) {
  EXPECT_TRUE(sslsim::RobotSpecs::descriptor()->FindFieldByName("custom")->is_repeated());
  EXPECT_TRUE(sslsim::RealismConfig::descriptor()->FindFieldByName("custom")->is_repeated());
  EXPECT_EQ(sslsim::TeleportBall::descriptor()->FindFieldByName("by_force")->number(), 9);
  EXPECT_EQ(sslsim::TeleportRobot::descriptor()->FindFieldByName("by_force")->number(), 9);
  // Section 1.9: the full ER-Force realism config, fields 16-18 included.
  EXPECT_EQ(sslsim::RealismConfigErForce::descriptor()->field_count(), 18);
}

}  // namespace
