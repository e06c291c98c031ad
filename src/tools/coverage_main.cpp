// Placeholder entry point; replaced by the real CLI.
#include <iostream>
int main() { std::cerr << "error: not built yet\n"; return 1; }
