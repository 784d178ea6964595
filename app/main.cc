#include "app/commands.h"

int main(int argc, char** argv) {
  return grove::app::Main(argc, argv);
}
