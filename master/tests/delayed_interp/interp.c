/* Delayed (delayed/delayed.c) as an FMU that interpolates inputs to second order. */
#define INTERPOLATES 1
#define GUID "{b5d9f3e2-6a1c-4e7b-8d20-9c4a1f6e3b57}"
#include "../delayed/delayed.c"
