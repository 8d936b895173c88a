/* count_collectives.c: a PMPI interposition library that counts the MPI collectives of a
 * process by the shared object (and nearest symbol) that called them.
 *
 * What it is. Every collective below (MPI_Allreduce, MPI_Bcast, MPI_Barrier, ...) is
 * defined here, counts the call and forwards it to its PMPI_ twin. The caller is
 * __builtin_return_address(0), resolved with dladdr() to dli_fname (the object) and
 * dli_sname (the exported function that holds the call; a hidden function of a stripped
 * object has no name there and is written ?+0xOFFSET, the return address relative to the
 * object's load address, for addr2line on an unstripped build). With SPHEXLO_COUNT_VIA=NAME a
 * call whose caller is not in the object whose path contains NAME, but that has a frame
 * of that object further up its stack (the plugin calling a LAMMPS helper that reduces),
 * also names that nearest frame.
 *
 * How it is used (unittest/python/test_collectives.py does this):
 *
 *   mpicc -shared -fPIC -O1 -o libcount_collectives.so count_collectives.c -ldl
 *   mpirun -np 2 env LD_PRELOAD=$PWD/libcount_collectives.so \
 *       SPHEXLO_COUNT_COLLECTIVES=/tmp/counts SPHEXLO_COUNT_VIA=sphexloplugin.so \
 *       lmp -in in.taylor3d
 *
 * Build it with the compiler wrapper of the very MPI that the program runs with (the
 * mpicc of the lammps wheel's MPICH, or Open MPI's for a LAMMPS built with Open MPI): the
 * PMPI_ calls are then ordinary links to that libmpi (same soname, so the loader shares
 * the one copy the program loads), not dlsym(RTLD_NEXT) look-ups, which miss a libmpi
 * that was loaded with RTLD_LOCAL (a LAMMPS loaded by Python's ctypes). LD_PRELOAD puts
 * these definitions first in the global scope, ahead of libmpi, for every object,
 * including a plugin that LAMMPS dlopen()s later. Preload it into the MPI ranks only
 * (env in front of the program), not into mpirun.
 *
 * Output. At MPI_Finalize (or, if the program never gets there, at exit) each rank
 * writes $SPHEXLO_COUNT_COLLECTIVES.<rank>: comment lines starting with '#' (the libmpi
 * that PMPI_Allreduce resolved to), then one line per (object, symbol, collective):
 *
 *   library<TAB>symbol<TAB>collective<TAB>count[<TAB>via<TAB>via_symbol]
 *
 * where the last two fields appear only for the calls attributed through
 * SPHEXLO_COUNT_VIA (via is the object's path, via_symbol its nearest symbol).
 * Symbols are demangled when the process has __cxa_demangle (C++ programs).
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <execinfo.h>
#include <link.h>
#include <mpi.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* clang-format off */
enum {
  C_ALLREDUCE, C_REDUCE, C_BCAST, C_ALLGATHER, C_ALLGATHERV, C_GATHER, C_GATHERV,
  C_SCATTER, C_SCATTERV, C_ALLTOALL, C_ALLTOALLV, C_ALLTOALLW, C_BARRIER, C_SCAN,
  C_EXSCAN, C_REDUCE_SCATTER, C_REDUCE_SCATTER_BLOCK, C_IALLREDUCE, C_IBCAST, C_IREDUCE,
  C_IBARRIER, C_COUNT
};
static const char *const coll_names[C_COUNT] = {
  "MPI_Allreduce", "MPI_Reduce", "MPI_Bcast", "MPI_Allgather", "MPI_Allgatherv",
  "MPI_Gather", "MPI_Gatherv", "MPI_Scatter", "MPI_Scatterv", "MPI_Alltoall",
  "MPI_Alltoallv", "MPI_Alltoallw", "MPI_Barrier", "MPI_Scan", "MPI_Exscan",
  "MPI_Reduce_scatter", "MPI_Reduce_scatter_block", "MPI_Iallreduce", "MPI_Ibcast",
  "MPI_Ireduce", "MPI_Ibarrier"};
/* clang-format on */

/* call sites: (return address, nearest frame in the SPHEXLO_COUNT_VIA object or NULL,
 * collective) -> count, in an open-addressing table */
#define NSLOTS 8192
struct slot {
  void *caller;
  void *via;
  int coll;
  long count;
};
static struct slot table[NSLOTS];
static long dropped;
static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static int rank = -1;
static int written;

/* address ranges of the SPHEXLO_COUNT_VIA object, found again when objects are added */
#define NRANGES 16
static const char *via_name;
static int via_checked;
static unsigned long long via_adds = ~0ULL;
static int nranges;
static uintptr_t range_lo[NRANGES], range_hi[NRANGES];

static int find_via(struct dl_phdr_info *info, size_t size, void *data)
{
  (void) size;
  (void) data;
  if (!info->dlpi_name || !strstr(info->dlpi_name, via_name)) return 0;
  for (int i = 0; i < info->dlpi_phnum && nranges < NRANGES; ++i) {
    const ElfW(Phdr) *ph = &info->dlpi_phdr[i];
    if (ph->p_type != PT_LOAD || !(ph->p_flags & PF_X)) continue;
    range_lo[nranges] = info->dlpi_addr + ph->p_vaddr;
    range_hi[nranges] = range_lo[nranges] + ph->p_memsz;
    ++nranges;
  }
  return 0;
}

static int adds_of(struct dl_phdr_info *info, size_t size, void *data)
{
  (void) size;
  *(unsigned long long *) data = info->dlpi_adds;
  return 1;
}

static int in_via(void *pc)
{
  for (int i = 0; i < nranges; ++i)
    if ((uintptr_t) pc >= range_lo[i] && (uintptr_t) pc < range_hi[i]) return 1;
  return 0;
}

/* the nearest frame above the caller that lies in the SPHEXLO_COUNT_VIA object, if the
 * caller itself does not (called with the lock held) */
static void *via_frame(void *caller)
{
  if (!via_checked) {
    via_name = getenv("SPHEXLO_COUNT_VIA");
    if (via_name && !*via_name) via_name = NULL;
    via_checked = 1;
  }
  if (!via_name) return NULL;
  unsigned long long adds = 0;
  dl_iterate_phdr(adds_of, &adds);
  if (adds != via_adds) {
    via_adds = adds;
    nranges = 0;
    dl_iterate_phdr(find_via, NULL);
  }
  if (nranges == 0 || in_via(caller)) return NULL;
  void *frames[128];
  int n = backtrace(frames, 128);
  for (int i = 2; i < n; ++i) /* 0: via_frame, 1: count() */
    if (in_via(frames[i])) return frames[i];
  return NULL;
}

static void count(int coll, void *caller)
{
  pthread_mutex_lock(&lock);
  void *via = via_frame(caller);
  uintptr_t h = ((uintptr_t) caller * 0x9E3779B97F4A7C15ULL) ^ ((uintptr_t) via * 31u) ^ coll;
  for (long probe = 0; probe < NSLOTS; ++probe) {
    struct slot *s = &table[(h + probe) % NSLOTS];
    if (s->count == 0) {
      s->caller = caller;
      s->via = via;
      s->coll = coll;
    }
    if (s->caller == caller && s->via == via && s->coll == coll) {
      ++s->count;
      pthread_mutex_unlock(&lock);
      return;
    }
  }
  ++dropped;
  pthread_mutex_unlock(&lock);
}

typedef char *(*demangle_fn)(const char *, char *, size_t *, int *);

static void name_of(void *pc, const char **lib, char *sym, size_t len)
{
  Dl_info info;
  *lib = "?";
  snprintf(sym, len, "?");
  /* pc - 1: the call instruction itself (a return address may be past the function) */
  if (!pc || !dladdr((char *) pc - 1, &info)) return;
  if (info.dli_fname && *info.dli_fname) *lib = info.dli_fname;
  if (!info.dli_sname) { /* a hidden function of a stripped object: its offset */
    snprintf(sym, len, "?+0x%lx", (unsigned long) ((char *) pc - (char *) info.dli_fbase));
    return;
  }
  demangle_fn demangle = (demangle_fn) dlsym(RTLD_DEFAULT, "__cxa_demangle");
  int status = -1;
  char *plain = demangle ? demangle(info.dli_sname, NULL, NULL, &status) : NULL;
  snprintf(sym, len, "%s", (plain && status == 0) ? plain : info.dli_sname);
  free(plain);
}

struct line {
  char *text; /* library<TAB>symbol<TAB>collective */
  char *via;  /* via<TAB>via_symbol, or "" */
  long count;
};

static int by_text(const void *a, const void *b)
{
  const struct line *x = a, *y = b;
  int c = strcmp(x->text, y->text);
  return c ? c : strcmp(x->via, y->via);
}

static void write_counts(void)
{
  const char *prefix = getenv("SPHEXLO_COUNT_COLLECTIVES");
  if (written || !prefix || !*prefix) return;
  if (rank < 0) { /* no MPI_Init here (a launcher the wrapper was preloaded into) */
    long calls = 0;
    for (long i = 0; i < NSLOTS; ++i) calls += table[i].count;
    if (calls == 0) return;
  }
  written = 1;
  char path[4096];
  if (rank >= 0)
    snprintf(path, sizeof path, "%s.%d", prefix, rank);
  else
    snprintf(path, sizeof path, "%s.pid%ld", prefix, (long) getpid());
  FILE *out = fopen(path, "w");
  if (!out) {
    fprintf(stderr, "count_collectives: cannot write %s\n", path);
    return;
  }
  Dl_info info;
  fprintf(out, "# count_collectives: rank %d pid %ld\n", rank, (long) getpid());
  if (dladdr((void *) &PMPI_Allreduce, &info) && info.dli_fname)
    fprintf(out, "# pmpi %s\n", info.dli_fname);
  if (dropped) fprintf(out, "# dropped %ld calls (table full)\n", dropped);
  /* one line per (object, symbol, collective[, via]): call sites of one function merged */
  pthread_mutex_lock(&lock);
  struct line *lines = calloc(NSLOTS, sizeof *lines);
  long nlines = 0;
  for (long i = 0; lines && i < NSLOTS; ++i) {
    const struct slot *s = &table[i];
    if (s->count == 0) continue;
    const char *lib;
    char sym[1024], text[4096];
    name_of(s->caller, &lib, sym, sizeof sym);
    snprintf(text, sizeof text, "%s\t%s\t%s", lib, sym, coll_names[s->coll]);
    lines[nlines].text = strdup(text);
    text[0] = '\0';
    if (s->via) {
      name_of(s->via, &lib, sym, sizeof sym);
      snprintf(text, sizeof text, "\t%s\t%s", lib, sym);
    }
    lines[nlines].via = strdup(text);
    lines[nlines].count = s->count;
    if (lines[nlines].text && lines[nlines].via) ++nlines;
  }
  pthread_mutex_unlock(&lock);
  if (lines) qsort(lines, nlines, sizeof *lines, by_text);
  for (long i = 0; i < nlines; ++i) {
    long total = lines[i].count;
    while (i + 1 < nlines && by_text(&lines[i + 1], &lines[i]) == 0) total += lines[++i].count;
    fprintf(out, "%s\t%ld%s\n", lines[i].text, total, lines[i].via);
  }
  for (long i = 0; lines && i < NSLOTS; ++i) {
    free(lines[i].text);
    free(lines[i].via);
  }
  free(lines);
  fclose(out);
}

__attribute__((destructor)) static void at_unload(void)
{
  write_counts();
}

static void started(void)
{
  int flag = 0;
  PMPI_Initialized(&flag);
  if (flag) PMPI_Comm_rank(MPI_COMM_WORLD, &rank);
  atexit(write_counts);
}

int MPI_Init(int *argc, char ***argv)
{
  int err = PMPI_Init(argc, argv);
  started();
  return err;
}

int MPI_Init_thread(int *argc, char ***argv, int required, int *provided)
{
  int err = PMPI_Init_thread(argc, argv, required, provided);
  started();
  return err;
}

int MPI_Finalize(void)
{
  write_counts();
  return PMPI_Finalize();
}

#define CALLER __builtin_return_address(0)

int MPI_Allreduce(const void *sbuf, void *rbuf, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c)
{
  count(C_ALLREDUCE, CALLER);
  return PMPI_Allreduce(sbuf, rbuf, n, t, op, c);
}

int MPI_Reduce(const void *sbuf, void *rbuf, int n, MPI_Datatype t, MPI_Op op, int root, MPI_Comm c)
{
  count(C_REDUCE, CALLER);
  return PMPI_Reduce(sbuf, rbuf, n, t, op, root, c);
}

int MPI_Bcast(void *buf, int n, MPI_Datatype t, int root, MPI_Comm c)
{
  count(C_BCAST, CALLER);
  return PMPI_Bcast(buf, n, t, root, c);
}

int MPI_Allgather(const void *sbuf, int sn, MPI_Datatype st, void *rbuf, int rn, MPI_Datatype rt,
                  MPI_Comm c)
{
  count(C_ALLGATHER, CALLER);
  return PMPI_Allgather(sbuf, sn, st, rbuf, rn, rt, c);
}

int MPI_Allgatherv(const void *sbuf, int sn, MPI_Datatype st, void *rbuf, const int rn[],
                   const int displs[], MPI_Datatype rt, MPI_Comm c)
{
  count(C_ALLGATHERV, CALLER);
  return PMPI_Allgatherv(sbuf, sn, st, rbuf, rn, displs, rt, c);
}

int MPI_Gather(const void *sbuf, int sn, MPI_Datatype st, void *rbuf, int rn, MPI_Datatype rt,
               int root, MPI_Comm c)
{
  count(C_GATHER, CALLER);
  return PMPI_Gather(sbuf, sn, st, rbuf, rn, rt, root, c);
}

int MPI_Gatherv(const void *sbuf, int sn, MPI_Datatype st, void *rbuf, const int rn[],
                const int displs[], MPI_Datatype rt, int root, MPI_Comm c)
{
  count(C_GATHERV, CALLER);
  return PMPI_Gatherv(sbuf, sn, st, rbuf, rn, displs, rt, root, c);
}

int MPI_Scatter(const void *sbuf, int sn, MPI_Datatype st, void *rbuf, int rn, MPI_Datatype rt,
                int root, MPI_Comm c)
{
  count(C_SCATTER, CALLER);
  return PMPI_Scatter(sbuf, sn, st, rbuf, rn, rt, root, c);
}

int MPI_Scatterv(const void *sbuf, const int sn[], const int displs[], MPI_Datatype st, void *rbuf,
                 int rn, MPI_Datatype rt, int root, MPI_Comm c)
{
  count(C_SCATTERV, CALLER);
  return PMPI_Scatterv(sbuf, sn, displs, st, rbuf, rn, rt, root, c);
}

int MPI_Alltoall(const void *sbuf, int sn, MPI_Datatype st, void *rbuf, int rn, MPI_Datatype rt,
                 MPI_Comm c)
{
  count(C_ALLTOALL, CALLER);
  return PMPI_Alltoall(sbuf, sn, st, rbuf, rn, rt, c);
}

int MPI_Alltoallv(const void *sbuf, const int sn[], const int sd[], MPI_Datatype st, void *rbuf,
                  const int rn[], const int rd[], MPI_Datatype rt, MPI_Comm c)
{
  count(C_ALLTOALLV, CALLER);
  return PMPI_Alltoallv(sbuf, sn, sd, st, rbuf, rn, rd, rt, c);
}

int MPI_Alltoallw(const void *sbuf, const int sn[], const int sd[], const MPI_Datatype st[],
                  void *rbuf, const int rn[], const int rd[], const MPI_Datatype rt[], MPI_Comm c)
{
  count(C_ALLTOALLW, CALLER);
  return PMPI_Alltoallw(sbuf, sn, sd, st, rbuf, rn, rd, rt, c);
}

int MPI_Barrier(MPI_Comm c)
{
  count(C_BARRIER, CALLER);
  return PMPI_Barrier(c);
}

int MPI_Scan(const void *sbuf, void *rbuf, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c)
{
  count(C_SCAN, CALLER);
  return PMPI_Scan(sbuf, rbuf, n, t, op, c);
}

int MPI_Exscan(const void *sbuf, void *rbuf, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c)
{
  count(C_EXSCAN, CALLER);
  return PMPI_Exscan(sbuf, rbuf, n, t, op, c);
}

int MPI_Reduce_scatter(const void *sbuf, void *rbuf, const int rn[], MPI_Datatype t, MPI_Op op,
                       MPI_Comm c)
{
  count(C_REDUCE_SCATTER, CALLER);
  return PMPI_Reduce_scatter(sbuf, rbuf, rn, t, op, c);
}

int MPI_Reduce_scatter_block(const void *sbuf, void *rbuf, int rn, MPI_Datatype t, MPI_Op op,
                             MPI_Comm c)
{
  count(C_REDUCE_SCATTER_BLOCK, CALLER);
  return PMPI_Reduce_scatter_block(sbuf, rbuf, rn, t, op, c);
}

int MPI_Iallreduce(const void *sbuf, void *rbuf, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c,
                   MPI_Request *req)
{
  count(C_IALLREDUCE, CALLER);
  return PMPI_Iallreduce(sbuf, rbuf, n, t, op, c, req);
}

int MPI_Ibcast(void *buf, int n, MPI_Datatype t, int root, MPI_Comm c, MPI_Request *req)
{
  count(C_IBCAST, CALLER);
  return PMPI_Ibcast(buf, n, t, root, c, req);
}

int MPI_Ireduce(const void *sbuf, void *rbuf, int n, MPI_Datatype t, MPI_Op op, int root,
                MPI_Comm c, MPI_Request *req)
{
  count(C_IREDUCE, CALLER);
  return PMPI_Ireduce(sbuf, rbuf, n, t, op, root, c, req);
}

int MPI_Ibarrier(MPI_Comm c, MPI_Request *req)
{
  count(C_IBARRIER, CALLER);
  return PMPI_Ibarrier(c, req);
}
