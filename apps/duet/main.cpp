#include <iostream>

int main() {
  std::cerr << "duet: not built yet\n";
  return 2;
}
