/* -*- c++ -*- ----------------------------------------------------------
   SPH-EXLO: the LAMMPS plugin registration record
------------------------------------------------------------------------- */

// The installed LAMMPS headers do not include lammpsplugin.h, so the record that
// LAMMPS's plugin loader (src/PLUGIN/plugin.cpp) expects is declared here. It must
// match the host ABI: the layout below is the one used by LAMMPS since the
// 2Jul2021 release (version, style, name, info, author, a union of factory pointers,
// and the dlopen handle), unchanged in 22Jul2025.

#ifndef SPH_EXLO_LAMMPSPLUGIN_H
#define SPH_EXLO_LAMMPSPLUGIN_H

extern "C" {
typedef void *(lammpsplugin_factory1) (void *);
typedef void *(lammpsplugin_factory2) (void *, int, char **);

typedef struct {
  const char *version;
  const char *style;
  const char *name;
  const char *info;
  const char *author;
  union {
    lammpsplugin_factory1 *v1;
    lammpsplugin_factory2 *v2;
  } creator;
  void *handle;
} lammpsplugin_t;

typedef void (*lammpsplugin_regfunc)(lammpsplugin_t *, void *);
void lammpsplugin_init(void *, void *, void *);
}

#endif
