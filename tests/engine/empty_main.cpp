// Compiled with only the generated public_headers.h in front of it (tests/CMakeLists.txt).
int main() { return 0; }
