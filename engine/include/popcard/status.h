// Errors as values: every public engine function returns a Status or a Result<T>.
// Nothing in the engine throws across its public interface; the wasm layer relies on it.
#pragma once

#include <exception>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace popcard {

/// Stable error codes. The numeric values are part of the JS API (error.code is the name).
enum class ErrorCode {
  Ok = 0,
  InvalidArgument,    ///< an option or argument is out of its documented range
  BadMagic,           ///< not a glTF/GLB file (wrong magic bytes)
  BadVersion,         ///< glTF version other than 2.x
  Truncated,          ///< the file ends inside a header, chunk or buffer
  ParseError,         ///< the JSON or GLB structure could not be parsed
  MissingBuffer,      ///< a buffer has no data (missing BIN chunk, external or empty URI)
  IndexOutOfRange,    ///< an index or accessor reference points outside its target
  NonFiniteVertex,    ///< a position is NaN or infinite
  RecursiveNodes,     ///< the node graph has a cycle
  NoScene,            ///< no scene or no node to draw
  NoTriangles,        ///< the scene holds no usable triangle
  TooLarge,           ///< input exceeds a configured size limit
  UnsupportedFeature, ///< e.g. Draco- or meshopt-compressed geometry
  Internal,           ///< a bug or resource exhaustion inside the engine
  SolveFailed,        ///< a linear system (e.g. the plate bending solve) is singular
};

/// The stable name of a code, e.g. "IndexOutOfRange"; used as error.code in JS.
const char* errorCodeName(ErrorCode code);

/// Outcome of an operation: Ok, or a code with a human-readable message that names the problem.
class Status {
 public:
  Status() = default;
  Status(ErrorCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status ok() { return {}; }
  bool isOk() const { return code_ == ErrorCode::Ok; }
  ErrorCode code() const { return code_; }
  const std::string& message() const { return message_; }

 private:
  ErrorCode code_ = ErrorCode::Ok;
  std::string message_;
};

/// A value or the Status explaining why there is none.
template <typename T>
class Result {
 public:
  Result(T value) : data_(std::move(value)) {}  // NOLINT: implicit by design
  Result(Status status) : data_(std::move(status)) {}  // NOLINT: implicit by design

  bool isOk() const { return std::holds_alternative<T>(data_); }
  /// Ok when a value is held.
  Status status() const { return isOk() ? Status::ok() : std::get<Status>(data_); }
  const T& value() const& { return std::get<T>(data_); }
  T& value() & { return std::get<T>(data_); }
  T&& value() && { return std::get<T>(std::move(data_)); }

 private:
  std::variant<T, Status> data_;
};

/// Runs `body` (returning a Status or a Result) and turns an exception that would leave it into
/// its Status: std::bad_alloc and std::length_error (a container past its size) into TooLarge,
/// "`what` needs more memory than is available", anything else into Internal. The engine's
/// public functions that allocate in proportion to their input run their work through it, so
/// that no exception crosses into a caller or into JS.
template <typename Body>
auto guarded(const char* what, Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return Status(ErrorCode::TooLarge, std::string(what) + " needs more memory than is available");
  } catch (const std::length_error&) {
    return Status(ErrorCode::TooLarge, std::string(what) + " needs more memory than is available");
  } catch (const std::exception& e) {
    return Status(ErrorCode::Internal, std::string(what) + " failed: " + e.what());
  }
}

}  // namespace popcard
