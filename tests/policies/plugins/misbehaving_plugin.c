/* A test plug-in that flies like the example (climb to 2 m, 3 m/s forward) with a recurrent
 * state (an integral of the height error, kept in its episode state), built in one variant per
 * way a plug-in can misbehave (PLUGIN_MODE): from its CALL-th act call of an episode on
 * (CALL = 5) it crashes, aborts, exits, hangs, returns a non-finite command, fails, or fails
 * when it cannot allocate 512 MiB; or it
 * hangs on its first act call in a process, or in create; or its metadata is NULL. Observation:
 * position, world velocity, R_WB column-major (15 values). */
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include "dodge/policies/dodgebench_policy_abi.h"

#define MODE_GOOD 0
#define MODE_SEGV 1
#define MODE_ABORT 2
#define MODE_EXIT 3
#define MODE_SLEEP 4
#define MODE_SLEEP_FIRST 5
#define MODE_NULL_METADATA 6
#define MODE_NAN 7
#define MODE_FAIL 8
#define MODE_SLEEP_CREATE 9
#define MODE_ALLOC 10
#define CALL 5

#ifndef PLUGIN_MODE
#define PLUGIN_MODE MODE_GOOD
#endif

typedef struct {
  int calls;
  double integral;
} Episode;

static int process_calls = 0;

int dodgebench_policy_abi_version(void) { return DODGEBENCH_POLICY_ABI_VERSION; }

const char* dodgebench_policy_metadata(void) {
#if PLUGIN_MODE == MODE_NULL_METADATA
  return NULL;
#else
  return "{\"format\": \"dodgebench-policy/1\", \"name\": \"misbehaving\", \"action\": \"ctbr\","
         " \"control_hz\": 50, \"recurrent\": true,"
         " \"observation\": [{\"component\": \"position\"}, {\"component\": \"velocity\", "
         "\"frame\": \"world\"}, {\"component\": \"rotation_matrix\", \"order\": "
         "\"column_major\"}]}";
#endif
}

void* dodgebench_policy_create(void) {
#if PLUGIN_MODE == MODE_SLEEP_CREATE
  sleep(60);
#endif
  return malloc(1);
}
void dodgebench_policy_destroy(void* policy) { free(policy); }
void* dodgebench_policy_episode_begin(const void* policy) {
  (void)policy;
  return calloc(1, sizeof(Episode));
}
void dodgebench_policy_episode_end(const void* policy, void* episode) {
  (void)policy;
  free(episode);
}

int dodgebench_policy_act(const void* policy, void* episode, const double* o, size_t n,
                          double* command) {
  (void)policy;
  Episode* e = (Episode*)episode;
  if (n != 15) return 1;
  ++process_calls;
  if (++e->calls >= CALL) {
#if PLUGIN_MODE == MODE_SEGV
    volatile int* volatile nowhere = NULL;
    *nowhere = 1;
#elif PLUGIN_MODE == MODE_ABORT
    abort();
#elif PLUGIN_MODE == MODE_EXIT
    exit(3);
#elif PLUGIN_MODE == MODE_SLEEP
    sleep(60);
#elif PLUGIN_MODE == MODE_FAIL
    return 2;
#elif PLUGIN_MODE == MODE_ALLOC
    void* big = malloc((size_t)512 << 20);
    if (big == NULL) return 3;
    free(big);
#endif
  }
#if PLUGIN_MODE == MODE_SLEEP_FIRST
  if (process_calls == 1) sleep(60);
#endif
  e->integral += 0.02 * (2.0 - o[2]);
  const double ax = 1.5 * (3.0 - o[3]);
  const double ay = 2.0 * (0.0 - o[1]) - 2.0 * o[4];
  const double az = 3.0 * (2.0 - o[2]) + 0.5 * e->integral - 2.5 * o[5] + 9.8066;
  const double zx = o[12], zy = o[13], zz = o[14];
  const double norm = sqrt(ax * ax + ay * ay + az * az);
  const double dx = ax / norm, dy = ay / norm, dz = az / norm;
  const double ex = zy * dz - zz * dy, ey = zz * dx - zx * dz, ez = zx * dy - zy * dx;
  command[0] = ax * zx + ay * zy + az * zz;
  command[1] = 8.0 * (o[6] * ex + o[7] * ey + o[8] * ez);
  command[2] = 8.0 * (o[9] * ex + o[10] * ey + o[11] * ez);
  command[3] = 0.0;
#if PLUGIN_MODE == MODE_NAN
  if (e->calls >= CALL) command[0] = NAN;
#endif
  return 0;
}

const char* dodgebench_policy_last_error(void* episode) {
  return ((Episode*)episode)->calls >= CALL ? "refusing from call 5 on" : "observation size";
}
