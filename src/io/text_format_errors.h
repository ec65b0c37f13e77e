#pragma once

#include <google/protobuf/io/tokenizer.h>

#include <string>

namespace hypark {

/// Keeps the first protobuf text-format error with its position (the parser
/// numbers lines and columns from 0; people count from 1).
class FirstErrorCollector : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int line, google::protobuf::io::ColumnNumber column, const std::string& message) override {
    if (!message_.empty()) return;
    message_ = std::to_string(line + 1) + ":" + std::to_string(column + 1) + ": " + message;
  }
  const std::string& message() const { return message_; }

 private:
  std::string message_;
};

}  // namespace hypark
