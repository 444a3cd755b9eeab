#pragma once
// Exceptions that carry the file (and location) they refer to. Programs catch these in
// main(), print the message, and exit non-zero.
#include <stdexcept>
#include <string>

namespace madem {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A problem in a contact table file: the message names file and dataset.
class TableError : public Error {
 public:
  using Error::Error;
};

/// A query outside what a table covers (radius or approach): never a silent zero.
class OutOfTableRange : public Error {
 public:
  using Error::Error;
};

}  // namespace madem

namespace madem::table {
using madem::OutOfTableRange;
using madem::TableError;
}  // namespace madem::table
