#include "app.h"

int main(int argc, char** argv) { return slcrender::main(argc, argv); }
