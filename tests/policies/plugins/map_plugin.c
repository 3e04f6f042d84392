/* A test plug-in that reads the static map (dodgebench_policy_act_map): its "command" reports
 * what the map answered, so that a test can compare it with the map queried directly. Built in
 * three variants: MAP_DECLARED (metadata says static_map: true) and MAP_EXPORTED (it exports
 * dodgebench_policy_act_map). Observation: position (3), quaternion (4). Command: the nearest
 * part's signed distance, the number of parts the query returned (k = 2), the distance a ray
 * along +x for 10 m travelled to a static surface (-1 without a hit), the map's size. */
#include <stdlib.h>

#include "dodge/policies/dodgebench_policy_abi.h"

int dodgebench_policy_abi_version(void) { return DODGEBENCH_POLICY_ABI_VERSION; }

const char* dodgebench_policy_metadata(void) {
  return "{\"format\": \"dodgebench-policy/1\", \"name\": \"map reader\", \"action\": \"ctbr\","
#if MAP_DECLARED
         " \"static_map\": true,"
#endif
         " \"observation\": [{\"component\": \"position\"}, {\"component\": \"quaternion\"}]}";
}

void* dodgebench_policy_create(void) { return malloc(1); }
void dodgebench_policy_destroy(void* policy) { free(policy); }
void* dodgebench_policy_episode_begin(const void* policy) {
  (void)policy;
  return malloc(1);
}
void dodgebench_policy_episode_end(const void* policy, void* episode) {
  (void)policy;
  free(episode);
}

int dodgebench_policy_act(const void* policy, void* episode, const double* o, size_t n,
                          double* command) {
  (void)policy, (void)episode, (void)o, (void)n, (void)command;
  return 1; /* this policy needs its map */
}

#if MAP_EXPORTED
int dodgebench_policy_act_map(const void* policy, void* episode, const double* o, size_t n,
                              const dodgebench_static_map* map, double* command) {
  (void)policy, (void)episode;
  if (n != 7) return 1;
  dodgebench_map_distance near[2];
  const size_t found = map->nearest(map->context, o, o + 3, 2, near);
  const double to[3] = {o[0] + 10.0, o[1], o[2]};
  double distance = -1.0, point[3], normal[3];
  if (!map->ray(map->context, o, to, &distance, point, normal)) distance = -1.0;
  command[0] = found > 0 ? near[0].distance : -1.0;
  command[1] = (double)found;
  command[2] = distance;
  command[3] = (double)map->size(map->context);
  return 0;
}
#endif
