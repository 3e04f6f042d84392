/* An example dodgebench policy plugin in plain C (dodgebench_policy_abi.h): it climbs to 2 m and
 * flies forward at 3 m/s with a proportional controller on its position and velocity, ignoring
 * obstacles. Build: cc -shared -fPIC -I policies/include example_plugin.c -o libexample_policy.so
 * Run:   dodgebench run --policy plugin:./libexample_policy.so */
#include <math.h>
#include <stdlib.h>

#include "dodge/policies/dodgebench_policy_abi.h"

#ifndef EXAMPLE_ABI_VERSION
#define EXAMPLE_ABI_VERSION DODGEBENCH_POLICY_ABI_VERSION
#endif

typedef struct {
  int steps;
} Episode;

int dodgebench_policy_abi_version(void) { return EXAMPLE_ABI_VERSION; }

const char* dodgebench_policy_metadata(void) {
  return "{\"format\": \"dodgebench-policy/1\", \"name\": \"example C plugin\", \"action\": "
         "\"ctbr\","
         " \"control_hz\": 50, \"recurrent\": false, \"action_delay_steps\": 1,"
         " \"observation\": [{\"component\": \"position\"}, {\"component\": \"velocity\", "
         "\"frame\": \"world\"},"
         " {\"component\": \"rotation_matrix\", \"order\": \"column_major\"}], \"obs_dim\": 15}";
}

void* dodgebench_policy_create(void) { return malloc(1); }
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
  if (n != 15) return 1;
  ((Episode*)episode)->steps++;
  /* Desired acceleration: forward speed 3 m/s, height 2 m, centre line y = 0. */
  const double ax = 1.5 * (3.0 - o[3]);
  const double ay = 2.0 * (0.0 - o[1]) - 2.0 * o[4];
  const double az = 3.0 * (2.0 - o[2]) - 2.5 * o[5] + 9.8066;
  /* Body z axis = third column of R_WB (column-major: o[12..14]). */
  const double zx = o[12], zy = o[13], zz = o[14];
  const double norm = sqrt(ax * ax + ay * ay + az * az);
  const double dx = ax / norm, dy = ay / norm, dz = az / norm;
  /* Rotation error z_b x z_des, in body axes via R^T (columns: body x o[6..8], body y o[9..11]). */
  const double ex = zy * dz - zz * dy, ey = zz * dx - zx * dz, ez = zx * dy - zy * dx;
  const double bx = o[6] * ex + o[7] * ey + o[8] * ez;
  const double by = o[9] * ex + o[10] * ey + o[11] * ez;
  command[0] = ax * zx + ay * zy + az * zz;
  command[1] = 8.0 * bx;
  command[2] = 8.0 * by;
  command[3] = 0.0;
  return 0;
}

const char* dodgebench_policy_last_error(void* episode) {
  (void)episode;
  return "observation size is not 15";
}
