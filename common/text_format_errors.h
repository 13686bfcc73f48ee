// Errors of protobuf text-format files (scenarios, AI configurations): the parser's first error
// with its place, and a message a user can act on.
#pragma once

#include <google/protobuf/io/tokenizer.h>

#include <string>

namespace susano {

/// Collects the parser's first error (0-based line and column); later ones follow from it.
class TextFormatFirstError : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override;

  bool found = false;
  int line = 0;
  int column = 0;
  std::string message;
};

/// The parser's message made plainer: an unexpected end of file asks whether a '}' is missing,
/// and 'Message type "pkg.X" has no field named "y"' becomes "unknown field 'y' in X (expected
/// one of: ...)" with X's fields. Other messages are returned unchanged.
std::string explain_text_format_error(const std::string& message);

}  // namespace susano
