// The AI's parameters from a protobuf text file (common/proto/ai_config.proto): checked field by
// field, every error naming the file, line, column and field.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "ai/ai_params.h"

namespace susano::ai {

/// A config file that cannot be used: "FILE:LINE:COLUMN: error: MESSAGE".
class AiConfigError : public std::runtime_error {
 public:
  AiConfigError(const std::string& path, int line, int column, const std::string& message);
  int line() const { return line_; }  // 1-based, 0 when the file could not be read
  int column() const { return column_; }

 private:
  int line_;
  int column_;
};

/// The defaults with the fields of `text` (the contents of `path`, for messages) applied.
/// Throws AiConfigError for a syntax error, an unknown field or a value outside its range.
AiParams parse_ai_config(std::string_view text, const std::string& path);

/// parse_ai_config of the file at `path`.
AiParams load_ai_config(const std::string& path);

}  // namespace susano::ai
