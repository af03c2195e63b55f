/* Deliberately does not compile: fixpipe-compare --program must report the compiler's message. */
#include <GL/osmesa.h>

int main(void) {
  return this_is_not_declared;
}
