#include "macromd/parallel/agreed_failure.hpp"

#include <fmt/format.h>

#include "macromd/core/instability_error.hpp"

namespace macromd {
namespace {

// "U" or "F" and the message of an exception.
std::string describe(std::exception_ptr failure) {
  try {
    std::rethrow_exception(failure);
  } catch (const AgreedFailure& e) {
    return (e.unstable ? "U" : "F") + std::string(e.what());
  } catch (const InstabilityError& e) {
    return "U" + std::string(e.what());
  } catch (const std::exception& e) {
    return "F" + std::string(e.what());
  } catch (...) {
    return "Fan unknown error";
  }
}

}  // namespace

void agree_on_failure(const Communicator& comm, std::exception_ptr failure) {
  const int first = comm.min(failure ? comm.rank() : comm.size());
  if (first == comm.size()) return;
  std::vector<std::byte> bytes;
  if (comm.rank() == first) bytes = bytes_of(describe(failure));
  comm.broadcast(bytes, first);
  const std::string text = string_of(bytes);
  const std::string message =
      first == 0 ? text.substr(1)
                 : fmt::format("on rank {} of {}: {}", first, comm.size(), text.substr(1));
  throw AgreedFailure(message, text.front() == 'U', first);
}

}  // namespace macromd
