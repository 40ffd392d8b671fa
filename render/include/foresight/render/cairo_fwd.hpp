#pragma once
// Cairo's drawing context, declared exactly as <cairo.h> declares it, so the
// package's headers need not include Cairo: foresight_cli links Cairo
// privately, and the commands, tests and fuzz targets that include these
// headers do not see its include path. Only the .cpp files include <cairo.h>.
typedef struct _cairo cairo_t;
