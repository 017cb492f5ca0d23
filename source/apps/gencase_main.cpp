// Placeholder until the gencase pipeline lands (issue 2).
int main() { return 1; }
