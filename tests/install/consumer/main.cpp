#include <iostream>

#include "duet/core/types.hpp"

int main() {
  duet::ObjectSet set;
  set.set(3);
  std::cout << "members " << duet::members(set).size() << "\n";
  return duet::members(set) == std::vector<duet::ObjectId>{3} ? 0 : 1;
}
