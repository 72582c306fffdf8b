#include "popcard/status.h"

namespace popcard {

const char* errorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::Ok: return "Ok";
    case ErrorCode::InvalidArgument: return "InvalidArgument";
    case ErrorCode::BadMagic: return "BadMagic";
    case ErrorCode::BadVersion: return "BadVersion";
    case ErrorCode::Truncated: return "Truncated";
    case ErrorCode::ParseError: return "ParseError";
    case ErrorCode::MissingBuffer: return "MissingBuffer";
    case ErrorCode::IndexOutOfRange: return "IndexOutOfRange";
    case ErrorCode::NonFiniteVertex: return "NonFiniteVertex";
    case ErrorCode::RecursiveNodes: return "RecursiveNodes";
    case ErrorCode::NoScene: return "NoScene";
    case ErrorCode::NoTriangles: return "NoTriangles";
    case ErrorCode::TooLarge: return "TooLarge";
    case ErrorCode::UnsupportedFeature: return "UnsupportedFeature";
    case ErrorCode::Internal: return "Internal";
    case ErrorCode::SolveFailed: return "SolveFailed";
  }
  return "Unknown";
}

}  // namespace popcard
