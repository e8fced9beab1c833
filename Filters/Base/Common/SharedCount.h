// A count one thread reads (a progress line) while others add to it: atomic, yet copied with the object that
// holds it.
#pragma once

#include <atomic>

namespace polycube
{

class SharedCount
{
public:
  SharedCount() = default;
  SharedCount(const SharedCount& other)
    : Value(other.Value.load())
  {
  }
  SharedCount& operator=(const SharedCount& other)
  {
    this->Value = other.Value.load();
    return *this;
  }
  SharedCount& operator=(int value)
  {
    this->Value = value;
    return *this;
  }
  SharedCount& operator++()
  {
    ++this->Value;
    return *this;
  }
  operator int() const { return this->Value.load(); }

private:
  std::atomic<int> Value{ 0 };
};

} // namespace polycube
