// One exception family for the whole project.
//
// suspension::Error         anything that stops a command with a message for the user;
// suspension::InputError    bad input: names the file, the key, the bad value and the
//                           allowed range, e.g.
//   scene.yaml: key 'concentration': value 0.8 is out of range; allowed: [0, 0.7]
// suspension::WriteError    an output could not be written (no space, permission, quota,
//                           file-size limit): names the file and the system's cause, e.g.
//   cannot write out/r.h5 (as out/r.h5.tmp.812): No space left on device; out/r.h5 is unchanged
// Programmer errors are assertions, not exceptions.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace suspension {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InputError : public Error {
 public:
  // file: the input file (or "<embedded>", "<command line>"); key: the full key path
  // ("thermostat.time_constant"); value: the offending value as written; allowed: the
  // allowed range or set; problem: what is wrong, defaults to "is not allowed".
  InputError(std::string file, std::string key, std::string value, std::string allowed,
             std::string problem = "is not allowed")
      : Error(file + ": key '" + key + "': value '" + value + "' " + problem +
              "; allowed: " + allowed),
        file_(std::move(file)),
        key_(std::move(key)),
        value_(std::move(value)),
        allowed_(std::move(allowed)) {}

  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& allowed() const { return allowed_; }

 private:
  std::string file_, key_, value_, allowed_;
};

class WriteError : public Error {
 public:
  // `file`: the file that could not be written; `error`: the errno of the failing call.
  WriteError(std::string message, std::string file, int error)
      : Error(std::move(message)), file_(std::move(file)), errno_(error) {}
  const std::string& file() const { return file_; }
  int error_number() const { return errno_; }

 private:
  std::string file_;
  int errno_ = 0;
};

}  // namespace suspension
