#include "common/text_format_errors.h"

#include <google/protobuf/descriptor.h>

namespace susano {

namespace pb = google::protobuf;

void TextFormatFirstError::AddError(int error_line, pb::io::ColumnNumber error_column,
                                    const std::string& error_message) {
  if (found) return;
  found = true;
  line = error_line;
  column = error_column;
  message = error_message;
}

std::string explain_text_format_error(const std::string& message) {
  const std::string at_end = "got: ";
  if (message.size() >= at_end.size() &&
      message.compare(message.size() - at_end.size(), at_end.size(), at_end) == 0) {
    return message + "the end of the file (is a '}' missing?)";
  }
  const std::string marker = "Message type \"";
  const auto start = message.find(marker);
  const auto field_marker = message.find("has no field named");
  if (start == std::string::npos || field_marker == std::string::npos) return message;
  const auto name_start = start + marker.size();
  const auto name_end = message.find('"', name_start);
  if (name_end == std::string::npos) return message;
  const std::string type = message.substr(name_start, name_end - name_start);
  const pb::Descriptor* d = pb::DescriptorPool::generated_pool()->FindMessageTypeByName(type);
  if (d == nullptr) return message;
  std::string fields;
  for (int i = 0; i < d->field_count(); ++i) {
    fields += (fields.empty() ? "" : ", ") + d->field(i)->name();
  }
  std::string short_name = type;
  if (const auto dot = short_name.rfind('.'); dot != std::string::npos) {
    short_name = short_name.substr(dot + 1);
  }
  const auto field_start = message.find('"', field_marker);
  const auto field_end =
      field_start == std::string::npos ? std::string::npos : message.find('"', field_start + 1);
  const std::string field = field_end == std::string::npos
                                ? std::string("?")
                                : message.substr(field_start + 1, field_end - field_start - 1);
  return "unknown field '" + field + "' in " + short_name + " (expected one of: " + fields + ")";
}

}  // namespace susano
