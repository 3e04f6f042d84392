/* The C ABI of dodgebench policy plugins, version 1. A plugin is a shared library exporting the
 * functions below; `dodgebench run --policy plugin:/path/libmine.so` loads it. All numbers are
 * doubles in SI units. The benchmark calls create once and shares the returned handle between
 * threads (act must be safe to call concurrently with different episode states); each episode
 * gets its own state from episode_begin.
 *
 * metadata returns a JSON (or YAML) text with the same keys as a TorchScript policy's
 * dodgebench.json: format "dodgebench-policy/1", name, action "ctbr", control_hz, recurrent,
 * observation (a preset name or a component list), optionally action_delay_steps and
 * vehicle_assumed. act writes 4 values: mass-normalised collective thrust (m/s^2) and body rates
 * (rad/s, body x, y, z); it returns 0 on success, anything else ends the episode as a policy
 * error (with the text of last_error, if the plugin provides it). */
#ifndef DODGEBENCH_POLICY_ABI_H_
#define DODGEBENCH_POLICY_ABI_H_

#include <stddef.h>

#define DODGEBENCH_POLICY_ABI_VERSION 1

#ifdef __cplusplus
extern "C" {
#endif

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

#ifdef __cplusplus
}
#endif

#endif /* DODGEBENCH_POLICY_ABI_H_ */
