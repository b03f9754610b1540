// The link check of a core layer (core/CMakeLists.txt): a program that links every object of one layer and
// only the layers below it. It is never run; that it links is the check.
int main() { return 0; }
