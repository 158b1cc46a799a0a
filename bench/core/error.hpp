#pragma once
// One error style for the whole library: exceptions, caught once in cli/.
// InputError is the user's to fix (bad file, bad flag: exit 2); DeviceError is
// the driver's or machine's (no context, GL failure: exit 1).
#include <stdexcept>
#include <string>

namespace litbench {

class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class DeviceError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace litbench
