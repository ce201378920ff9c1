/* Delayed (delayed/delayed.c) as an FMU that cannot interpolate inputs. */
#define INTERPOLATES 0
#define GUID "{8c2e5a71-3d4f-4b9a-a6e1-5f0c7d2b9e14}"
#include "../delayed/delayed.c"
