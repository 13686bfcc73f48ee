// Counts heap allocations made through the global operator new in this test executable, so that
// tests can check that per-tick code allocates nothing.
#pragma once

#include <cstddef>

namespace susano::test {

/// Calls of the global operator new (all non-aligned forms) since the program started.
std::size_t allocation_count();

/// Allocations made while it lived: construct before the code under test, read after.
class AllocationCounter {
 public:
  AllocationCounter() : start_(allocation_count()) {}
  std::size_t allocations() const { return allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace susano::test
