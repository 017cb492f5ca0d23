// Placeholder until the solver lands (issue 3).
#include <cstdio>
int main() {
    std::fputs("blocksph: the solver is not built yet\n", stderr);
    return 1;
}
