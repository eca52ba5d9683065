/* Compiled by tests/header.rs with the official FMI 2.0 headers (fmpy/c-code):
 * every prototype of curvebridge_fmi2.h redeclares a function that fmi2Functions.h
 * declares, so a type that differs from the standard's is a compile error; the
 * _Static_asserts in the header check the layout of the callback struct and the enum
 * values as Rust defines them. */
#include "fmi2Functions.h"
#include "curvebridge_fmi2.h"

int main(void) { return 0; }
