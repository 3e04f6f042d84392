/* The C ABI of dodgebench policy plugins, version 1. A plugin is a shared library exporting the
 * functions below; `dodgebench run --policy plugin:/path/libmine.so` loads it. All numbers are
 * doubles in SI units. By default the benchmark runs a plugin in worker processes, each of which
 * calls create once and flies one episode at a time (a crash, exit or hang costs that episode;
 * docs/guide/submitting.md); with `--in-process` it calls create once and shares the returned
 * handle between threads (act must then be safe to call concurrently with different episode
 * states). Each episode gets its own state from episode_begin.
 *
 * metadata returns a JSON (or YAML) text with the same keys as a TorchScript policy's
 * dodgebench.json: format "dodgebench-policy/1", name, action "ctbr", control_hz, recurrent,
 * observation (a preset name or a component list), optionally action_delay_steps and
 * vehicle_assumed. act writes 4 values: mass-normalised collective thrust (m/s^2) and body rates
 * (rad/s, body x, y, z); it returns 0 on success, anything else ends the episode as a policy
 * error (with the text of last_error, if the plugin provides it).
 *
 * A plugin that reads the scenario's static map (its static obstacles and environment mesh, as
 * a prior map of the course gives them; never the moving obstacles) says `"static_map": true`
 * in its metadata and exports act_map, which the benchmark then calls in place of act (act is
 * still exported; it may simply fail) with a map the plugin may query during that call only. Such a
 * policy is ranked in the `+map` class. The map's functions are safe to call from any thread. */
#ifndef DODGEBENCH_POLICY_ABI_H_
#define DODGEBENCH_POLICY_ABI_H_

#include <stddef.h>

#define DODGEBENCH_POLICY_ABI_VERSION 1

#ifdef __cplusplus
extern "C" {
#endif

/* One part of the static map near the drone body: its index (parts are in scenario order), the
 * signed surface distance (m; negative when penetrating, 0 when touching a mesh) and the nearest
 * points on the drone body and on the part, world coordinates. */
typedef struct dodgebench_map_distance {
  size_t part;
  double distance;
  double point_on_drone[3];
  double point_on_part[3];
} dodgebench_map_distance;

typedef struct dodgebench_static_map {
  const void* context;
  /* The number of static parts. */
  size_t (*size)(const void* context);
  /* The k parts nearest to the drone body at position p_WB (m) and attitude q_WB (w, x, y, z),
   * nearest first, written to out (room for k); returns how many were written (fewer when the
   * map has fewer parts). */
  size_t (*nearest)(const void* context, const double p_WB[3], const double q_WB[4], size_t k,
                    dodgebench_map_distance* out);
  /* The first static surface on the segment from `from` to `to` (world, m): returns 1 and
   * writes its distance from `from`, the point and the surface normal (facing the ray), or
   * returns 0 when the segment hits nothing. */
  int (*ray)(const void* context, const double from[3], const double to[3], double* distance,
             double point[3], double normal[3]);
} dodgebench_static_map;

int dodgebench_policy_abi_version(void);
const char* dodgebench_policy_metadata(void);
void* dodgebench_policy_create(void);
void dodgebench_policy_destroy(void* policy);
void* dodgebench_policy_episode_begin(const void* policy);
void dodgebench_policy_episode_end(const void* policy, void* episode);
int dodgebench_policy_act(const void* policy, void* episode, const double* observation,
                          size_t observation_size, double* command);
/* Optional. */
const char* dodgebench_policy_last_error(void* episode);
/* Required when the metadata says "static_map": true (and then called in place of act). */
int dodgebench_policy_act_map(const void* policy, void* episode, const double* observation,
                              size_t observation_size, const dodgebench_static_map* map,
                              double* command);

#ifdef __cplusplus
}
#endif

#endif /* DODGEBENCH_POLICY_ABI_H_ */
