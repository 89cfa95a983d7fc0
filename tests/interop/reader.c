/* fourlegs_interop_reader: joins a running fourlegs match with Cyclone DDS instead of Fast
 * DDS, reads gc/state and team/message with C types that idlc generated from the same IDL
 * files, and checks their content. If it passes, the contracts are plain DDS (RTPS wire
 * protocol, XCDR1 data): any vendor's participant can join a match.
 *
 * Exit status: 0 when it read a valid GameState and TeamMessages from the expected number of
 * distinct players (a one-line JSON summary goes to stdout); 1 when something was missing or
 * a field of a sample was wrong (the reason goes to stderr); 2 on bad arguments. */

#include "game_state.h"
#include "team_message.h"

#include <dds/dds.h>

#include <errno.h>
#include <signal.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { EXIT_PASSED = 0, EXIT_CHECK_FAILED = 1, EXIT_BAD_ARGUMENTS = 2 };

#define PROGRAM "fourlegs_interop_reader"
#define TEAMS 2
#define PLAYERS_PER_TEAM 4
/* Highest penalty code of spec/reference-facts.md (DAMAGE); 0 = not penalised. */
#define MAX_PENALTY_CODE 9
/* The team/message time to reach the ball is clipped to this (team_message.idl). */
#define TIME_TO_REACH_BALL_CLIP_MS 32767
/* league/roles.hpp: none 0, attacker 1, supporter 2, striker 3, defender 4, goalie 5. */
#define MAX_ROLE_CODE 5
#define GOALIE_ROLE_CODE 5
/* league/field.hpp: the field and the widest carpet margin beyond it. */
#define FIELD_WIDTH_CM 363.0
#define FIELD_LENGTH_CM 542.0
#define CARPET_MARGIN_CM 29.0
/* Samples taken per dds_take call; each drain takes until none are left. */
#define TAKE_BATCH 32
/* How often the wait loop looks at the clock and at signals. */
#define WAIT_SLICE DDS_MSECS(200)
/* team_comms/qos.hpp kLivelinessLease: every fourlegs writer offers automatic liveliness
 * with this lease; a reader must request the same or longer. */
#define LIVELINESS_LEASE DDS_SECS(1)

/* The fourlegs participants (team_comms/participant.cpp) use UDPv4 on 127.0.0.1 only, no
 * multicast, and unicast discovery to 127.0.0.1 for participant indices 0..31
 * (kMaxParticipantsPerHost). This participant does the same, so it finds them by probing the
 * same ports (7400 + 250 * domain + 10 + 2 * index) and never sends to any other address.
 *
 * SPDPInterval: Cyclone answers a new participant's announcement once, at once, and by default
 * announces itself again only after a second (to that peer) or eight (to all peers). A Fast DDS
 * 2.9 participant that has just started drops what arrives before its receivers are registered
 * (it announces itself first), so that one answer is sometimes lost; in lock-step a short match
 * can be over before the next. Announcing every 250 ms, as the fourlegs participants do (a
 * quarter of their 1 s lease), bounds the delay.
 *
 * The configuration is set here, not taken from CYCLONEDDS_URI, so the test cannot pick up
 * a developer's environment. */
static const char CONFIG_HEAD[] =
    "<CycloneDDS><Domain id=\"any\">"
    "<General>"
    "<Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast>"
    "</General>"
    "<Discovery>"
    "<ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers>"
    "<SPDPInterval>250ms</SPDPInterval>"
    "</Discovery>";
static const char CONFIG_TRACE_HEAD[] =
    "<Tracing><Verbosity>finest</Verbosity><OutputFile>";
static const char CONFIG_TRACE_TAIL[] = "</OutputFile></Tracing>";
static const char CONFIG_TAIL[] = "</Domain></CycloneDDS>";

/* A secure match (docs/security.md): the reader joins with the match's own `tool/reader`
 * identity (RUN/security/tool_reader.pem, signed by the match's CA) and the match's signed
 * governance and permissions, through Cyclone's builtin plugins (PKI-DH, access control,
 * AES-GCM-GMAC). Debian keeps the plugins beside libddsc, in a folder the loader does not
 * search, so CMake finds it (SECURITY_PLUGIN_DIR). The reader's subject makes it begin every
 * authentication handshake (comms/security.hpp, kToolReaderUnit): Cyclone 0.10 cannot reply
 * to the one Fast DDS 2.9.1 begins. */
#ifndef SECURITY_PLUGIN_DIR
#define SECURITY_PLUGIN_DIR ""
#endif
static const char SECURITY_FORMAT[] =
    "<Security>"
    "<Authentication>"
    "<Library path=\"%s/libdds_security_auth.so\" initFunction=\"init_authentication\""
    " finalizeFunction=\"finalize_authentication\"/>"
    "<IdentityCertificate>file:%s/tool_reader.pem</IdentityCertificate>"
    "<IdentityCA>file:%s/ca.pem</IdentityCA>"
    "<PrivateKey>file:%s/tool_reader.key</PrivateKey>"
    "</Authentication>"
    "<AccessControl>"
    "<Library path=\"%s/libdds_security_ac.so\" initFunction=\"init_access_control\""
    " finalizeFunction=\"finalize_access_control\"/>"
    "<Governance>file:%s/governance.p7s</Governance>"
    "<PermissionsCA>file:%s/ca.pem</PermissionsCA>"
    "<Permissions>file:%s/permissions.p7s</Permissions>"
    "</AccessControl>"
    "<Cryptographic>"
    "<Library path=\"%s/libdds_security_crypto.so\" initFunction=\"init_crypto\""
    " finalizeFunction=\"finalize_crypto\"/>"
    "</Cryptographic>"
    "</Security>";

struct options {
  long domain;
  long expect_players;
  long timeout_s;
  long half_secs;
  bool expect_roles;
  const char *trace_file;
  const char *security_dir;
};

struct progress {
  unsigned long states_read;
  unsigned long team_messages_read;
  unsigned long messages_per_player[TEAMS][PLAYERS_PER_TEAM];
  long players_heard;
  bool have_state;
  fourlegs_GameState last_state;
};

struct entities {
  dds_entity_t domain;
  dds_entity_t participant;
  dds_entity_t state_reader;
  dds_entity_t team_reader;
  dds_entity_t waitset;
};

static volatile sig_atomic_t interrupted = 0;

static void on_signal(int signal_number) {
  (void)signal_number;
  interrupted = 1;
}

static void usage(FILE *out) {
  fprintf(out,
          "usage: " PROGRAM " --domain N --half-secs S [--expect-players N] [--timeout-s S]\n"
          "                               [--expect-roles] [--trace FILE]\n"
          "  --domain N            DDS domain id of the running match (0-232), required\n"
          "  --half-secs S         configured half length; gc/state secs_remaining may not\n"
          "                        exceed it, required\n"
          "  --expect-players N    distinct (team, player) pairs to hear on team/message\n"
          "                        (0-8, default 1)\n"
          "  --timeout-s S         give up after S seconds (1-3600, default 30)\n"
          "  --expect-roles        the agents run the onboard stack: require role codes\n"
          "                        0..5 (goalie only for player 1), poses on the carpet\n"
          "  --trace FILE          write a Cyclone DDS trace (finest) to FILE\n"
          "  --security-dir DIR    join a secure match (match.security on) with the\n"
          "                        tool/reader identity of its folder DIR (RUN/security)\n");
}

static bool parse_long(const char *text, long low, long high, long *value) {
  char *end = NULL;
  errno = 0;
  const long parsed = strtol(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || parsed < low || parsed > high) return false;
  *value = parsed;
  return true;
}

/* Returns -1 when the arguments are good, else the exit status. */
static int parse_arguments(int argc, char **argv, struct options *options) {
  static const struct {
    const char *name;
    long low, high;
    size_t offset;
  } numbers[] = {
      {"--domain", 0, 232, offsetof(struct options, domain)},
      {"--expect-players", 0, TEAMS * PLAYERS_PER_TEAM, offsetof(struct options, expect_players)},
      {"--timeout-s", 1, 3600, offsetof(struct options, timeout_s)},
      {"--half-secs", 1, 86400, offsetof(struct options, half_secs)},
  };
  *options = (struct options){.domain = -1, .expect_players = 1, .timeout_s = 30, .half_secs = -1};
  for (int i = 1; i < argc; ++i) {
    const char *arg = argv[i];
    if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
      usage(stdout);
      return EXIT_PASSED;
    }
    if (strcmp(arg, "--expect-roles") == 0) {
      options->expect_roles = true;
      continue;
    }
    if (strcmp(arg, "--trace") == 0) {
      if (i + 1 >= argc || argv[i + 1][0] == '\0' || strpbrk(argv[i + 1], "<>&\"'") != NULL) {
        fprintf(stderr, PROGRAM ": --trace needs a file name without <>&\"' characters\n");
        return EXIT_BAD_ARGUMENTS;
      }
      options->trace_file = argv[++i];
      continue;
    }
    if (strcmp(arg, "--security-dir") == 0) {
      if (i + 1 >= argc || argv[i + 1][0] == '\0' || strpbrk(argv[i + 1], "<>&\"'%") != NULL) {
        fprintf(stderr,
                PROGRAM ": --security-dir needs a folder name without <>&\"'%% characters\n");
        return EXIT_BAD_ARGUMENTS;
      }
      options->security_dir = argv[++i];
      continue;
    }
    bool known = false;
    for (size_t n = 0; n < sizeof numbers / sizeof numbers[0]; ++n) {
      if (strcmp(arg, numbers[n].name) != 0) continue;
      known = true;
      long *target = (long *)((char *)options + numbers[n].offset);
      if (i + 1 >= argc || !parse_long(argv[i + 1], numbers[n].low, numbers[n].high, target)) {
        fprintf(stderr, PROGRAM ": %s needs an integer from %ld to %ld%s%s\n", arg, numbers[n].low,
                numbers[n].high, i + 1 < argc ? ", not " : "", i + 1 < argc ? argv[i + 1] : "");
        return EXIT_BAD_ARGUMENTS;
      }
      ++i;
      break;
    }
    if (!known) {
      fprintf(stderr, PROGRAM ": unknown argument '%s'\n", arg);
      usage(stderr);
      return EXIT_BAD_ARGUMENTS;
    }
  }
  if (options->security_dir) {
    static const char *const needed[] = {"ca.pem", "tool_reader.pem", "tool_reader.key",
                                         "governance.p7s", "permissions.p7s"};
    for (size_t n = 0; n < sizeof needed / sizeof needed[0]; ++n) {
      char path[4096];
      snprintf(path, sizeof path, "%s/%s", options->security_dir, needed[n]);
      FILE *file = fopen(path, "r");
      if (!file) {
        fprintf(stderr,
                PROGRAM ": --security-dir: cannot read %s (%s); give the security folder of a "
                        "match with match.security on (RUN/security)\n",
                path, strerror(errno));
        return EXIT_BAD_ARGUMENTS;
      }
      fclose(file);
    }
  }
  if (options->domain < 0 || options->half_secs < 0) {
    fprintf(stderr, PROGRAM ": %s is required\n", options->domain < 0 ? "--domain" : "--half-secs");
    usage(stderr);
    return EXIT_BAD_ARGUMENTS;
  }
  return -1;
}

static const char *phase_name(fourlegs_GamePhase phase) {
  switch (phase) {
    case fourlegs_STATE_INITIAL: return "INITIAL";
    case fourlegs_STATE_READY: return "READY";
    case fourlegs_STATE_SET: return "SET";
    case fourlegs_STATE_PLAYING: return "PLAYING";
    case fourlegs_STATE_FINISHED: return "FINISHED";
  }
  return "UNKNOWN";
}

static const char *team_name(unsigned team) { return team == fourlegs_TEAM_BLUE ? "blue" : "red"; }

/* Each check stops at the first wrong field and writes "<field> is <value>, expected <what>"
 * into why. */
static bool fail(char *why, size_t why_size, const char *format, ...) {
  va_list args;
  va_start(args, format);
  vsnprintf(why, why_size, format, args);
  va_end(args);
  return false;
}

static bool check_game_state(const fourlegs_GameState *state, long half_secs, char *why,
                             size_t why_size) {
  if (state->header.sender.kind != fourlegs_PROCESS_GAME_CONTROLLER) {
    return fail(why, why_size, "header.sender.kind is %d, expected PROCESS_GAME_CONTROLLER (%d)",
                (int)state->header.sender.kind, (int)fourlegs_PROCESS_GAME_CONTROLLER);
  }
  if (state->state < fourlegs_STATE_INITIAL || state->state > fourlegs_STATE_FINISHED) {
    return fail(why, why_size, "state is %d, expected 0..4 (INITIAL..FINISHED)", (int)state->state);
  }
  if (state->secs_remaining > (unsigned long)half_secs) {
    return fail(why, why_size, "secs_remaining is %lu, expected at most the half length %ld",
                (unsigned long)state->secs_remaining, half_secs);
  }
  if (state->kick_off_team != fourlegs_TEAM_BLUE && state->kick_off_team != fourlegs_TEAM_RED) {
    return fail(why, why_size, "kick_off_team is %u, expected 0 (blue) or 1 (red)",
                (unsigned)state->kick_off_team);
  }
  for (unsigned colour = 0; colour < TEAMS; ++colour) {
    const fourlegs_TeamInfo *team = &state->teams[colour];
    if (team->team_colour != colour) {
      return fail(why, why_size, "teams[%u].team_colour is %u, expected %u", colour,
                  (unsigned)team->team_colour, colour);
    }
    if (team->team_number != colour + 1) {
      return fail(why, why_size, "teams[%u].team_number is %u, expected %u", colour,
                  (unsigned)team->team_number, colour + 1);
    }
    for (unsigned p = 0; p < PLAYERS_PER_TEAM; ++p) {
      if (team->players[p].penalty > MAX_PENALTY_CODE) {
        return fail(why, why_size, "teams[%u].players[%u].penalty is %u, expected 0..%d", colour, p,
                    (unsigned)team->players[p].penalty, MAX_PENALTY_CODE);
      }
    }
  }
  return true;
}

static bool check_team_message(const fourlegs_TeamMessage *message, bool expect_roles,
                               char *why, size_t why_size) {
  if (message->team != fourlegs_TEAM_BLUE && message->team != fourlegs_TEAM_RED) {
    return fail(why, why_size, "team is %u, expected 0 (blue) or 1 (red)", (unsigned)message->team);
  }
  if (message->player < 1 || message->player > PLAYERS_PER_TEAM) {
    return fail(why, why_size, "player is %u, expected 1..%d", (unsigned)message->player,
                PLAYERS_PER_TEAM);
  }
  const fourlegs_Sender *sender = &message->header.sender;
  if (sender->kind != fourlegs_PROCESS_ROBOT_AGENT) {
    return fail(why, why_size, "header.sender.kind is %d, expected PROCESS_ROBOT_AGENT (%d)",
                (int)sender->kind, (int)fourlegs_PROCESS_ROBOT_AGENT);
  }
  if (sender->team != message->team) {
    return fail(why, why_size, "header.sender.team is %u, expected %u (the key's team)",
                (unsigned)sender->team, (unsigned)message->team);
  }
  if (sender->player != message->player) {
    return fail(why, why_size, "header.sender.player is %u, expected %u (the key's player)",
                (unsigned)sender->player, (unsigned)message->player);
  }
  if (expect_roles) {
    /* Real agents: a role code of league/roles.hpp (0 none .. 5 goalie), the goalie role only
     * for player 1, a finite pose on the carpet, and a time to reach ball within its clip. */
    if (message->role > MAX_ROLE_CODE) {
      return fail(why, why_size, "role is %u, expected 0..%d", (unsigned)message->role, MAX_ROLE_CODE);
    }
    if (message->role == GOALIE_ROLE_CODE && message->player != 1) {
      return fail(why, why_size, "player %u announces the goalie role, which only player 1 plays",
                  (unsigned)message->player);
    }
    const fourlegs_Pose2D *pose = &message->self.pose;
    if (!(pose->x_cm >= -CARPET_MARGIN_CM && pose->x_cm <= FIELD_WIDTH_CM + CARPET_MARGIN_CM &&
          pose->y_cm >= -CARPET_MARGIN_CM && pose->y_cm <= FIELD_LENGTH_CM + CARPET_MARGIN_CM)) {
      return fail(why, why_size, "self pose (%g, %g) is off the carpet", (double)pose->x_cm, (double)pose->y_cm);
    }
    if (message->time_to_reach_ball_ms < -TIME_TO_REACH_BALL_CLIP_MS) {
      return fail(why, why_size, "time_to_reach_ball_ms is %d, below -%d", (int)message->time_to_reach_ball_ms,
                  TIME_TO_REACH_BALL_CLIP_MS);
    }
  }
  return true;
}

/* Takes every waiting sample of one reader and checks it. Returns false (with the reason in
 * why) on the first invalid sample. */
static bool drain_game_states(dds_entity_t reader, const struct options *options,
                              struct progress *progress, char *why, size_t why_size) {
  void *samples[TAKE_BATCH] = {NULL};
  dds_sample_info_t infos[TAKE_BATCH];
  for (;;) {
    const dds_return_t n = dds_take(reader, samples, infos, TAKE_BATCH, TAKE_BATCH);
    if (n < 0) {
      snprintf(why, why_size, "gc/state: dds_take failed: %s", dds_strretcode(n));
      return false;
    }
    if (n == 0) return true;
    bool ok = true;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const fourlegs_GameState *state = samples[i];
      char field[256];
      if (!check_game_state(state, options->half_secs, field, sizeof field)) {
        snprintf(why, why_size, "gc/state sample %lu (revision %lu, frame %lu, state %d): %s",
                 progress->states_read + 1, (unsigned long)state->revision,
                 (unsigned long)state->header.frame, (int)state->state, field);
        ok = false;
        break;
      }
      ++progress->states_read;
      progress->have_state = true;
      progress->last_state = *state;
    }
    dds_return_loan(reader, samples, n);
    if (!ok) return false;
  }
}

static bool drain_team_messages(dds_entity_t reader, const struct options *options,
                                struct progress *progress, char *why, size_t why_size) {
  void *samples[TAKE_BATCH] = {NULL};
  dds_sample_info_t infos[TAKE_BATCH];
  for (;;) {
    const dds_return_t n = dds_take(reader, samples, infos, TAKE_BATCH, TAKE_BATCH);
    if (n < 0) {
      snprintf(why, why_size, "team/message: dds_take failed: %s", dds_strretcode(n));
      return false;
    }
    if (n == 0) return true;
    bool ok = true;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const fourlegs_TeamMessage *message = samples[i];
      char field[256];
      if (!check_team_message(message, options->expect_roles, field, sizeof field)) {
        snprintf(why, why_size, "team/message sample %lu (team %u, player %u, frame %lu): %s",
                 progress->team_messages_read + 1, (unsigned)message->team,
                 (unsigned)message->player, (unsigned long)message->header.frame, field);
        ok = false;
        break;
      }
      ++progress->team_messages_read;
      if (progress->messages_per_player[message->team][message->player - 1]++ == 0) {
        ++progress->players_heard;
      }
    }
    dds_return_loan(reader, samples, n);
    if (!ok) return false;
  }
}

static bool finished(const struct options *options, const struct progress *progress) {
  return progress->have_state && progress->players_heard >= options->expect_players;
}

static void print_players(FILE *out, const struct progress *progress, bool json) {
  bool first = true;
  for (unsigned team = 0; team < TEAMS; ++team) {
    for (unsigned p = 0; p < PLAYERS_PER_TEAM; ++p) {
      if (progress->messages_per_player[team][p] == 0) continue;
      fprintf(out, json ? "%s\"%s/%u\"" : "%s%s/%u", first ? "" : json ? "," : " ", team_name(team),
              p + 1);
      first = false;
    }
  }
  if (first && !json) fputs("none", out);
}

static void print_summary(const struct options *options, const struct progress *progress) {
  const fourlegs_GameState *last = &progress->last_state;
  printf("{\"domain\":%ld,\"states_read\":%lu,\"team_messages_read\":%lu,\"players_heard\":%ld,"
         "\"players\":[",
         options->domain, progress->states_read, progress->team_messages_read,
         progress->players_heard);
  print_players(stdout, progress, true);
  printf("],\"last_state\":{\"state\":\"%s\",\"first_half\":%s,\"secs_remaining\":%lu,"
         "\"revision\":%lu,\"game_time_ms\":%lu,\"kick_off_team\":%u}}\n",
         phase_name(last->state), last->first_half ? "true" : "false",
         (unsigned long)last->secs_remaining, (unsigned long)last->revision,
         (unsigned long)last->game_time_ms, (unsigned)last->kick_off_team);
}

/* What the reader saw of the writers: tells a discovery failure (no writer matched) from a
 * data failure (matched, but nothing arrived or nothing decoded). */
static void report_endpoint(dds_entity_t reader, const char *topic) {
  dds_subscription_matched_status_t matched = {0};
  dds_requested_incompatible_qos_status_t incompatible = {0};
  dds_sample_rejected_status_t rejected = {0};
  dds_get_subscription_matched_status(reader, &matched);
  dds_get_requested_incompatible_qos_status(reader, &incompatible);
  dds_get_sample_rejected_status(reader, &rejected);
  fprintf(stderr, PROGRAM ":   %s: %lu writer(s) matched now, %lu ever", topic,
          (unsigned long)matched.current_count, (unsigned long)matched.total_count);
  if (incompatible.total_count > 0) {
    fprintf(stderr, "; %lu writer(s) offered incompatible QoS (last policy id %lu)",
            (unsigned long)incompatible.total_count, (unsigned long)incompatible.last_policy_id);
  }
  if (rejected.total_count > 0) {
    fprintf(stderr, "; %lu sample(s) rejected", (unsigned long)rejected.total_count);
  }
  fputc('\n', stderr);
  if (matched.total_count == 0) {
    fprintf(stderr, PROGRAM ":     no writer matched: discovery failed or the match is not running "
                    "on this domain (rerun with --trace FILE)\n");
  }
}

static void report_missing(const struct options *options, const struct progress *progress,
                           const struct entities *dds, const char *why) {
  fprintf(stderr, PROGRAM ": %s on domain %ld:\n", why, options->domain);
  if (!progress->have_state) {
    fprintf(stderr, PROGRAM ":   no valid gc/state sample read\n");
  }
  if (progress->players_heard < options->expect_players) {
    fprintf(stderr, PROGRAM ":   team/message heard from %ld of %ld expected players (heard: ",
            progress->players_heard, options->expect_players);
    print_players(stderr, progress, false);
    fputs(")\n", stderr);
  }
  report_endpoint(dds->state_reader, "gc/state");
  report_endpoint(dds->team_reader, "team/message");
}

static char *build_config(const struct options *options) {
  size_t size = sizeof CONFIG_HEAD + sizeof CONFIG_TAIL;
  if (options->trace_file) {
    size += sizeof CONFIG_TRACE_HEAD + strlen(options->trace_file) + sizeof CONFIG_TRACE_TAIL;
  }
  const char *dir = options->security_dir;
  const char *plugins = SECURITY_PLUGIN_DIR;
  if (dir) size += sizeof SECURITY_FORMAT + 3 * strlen(plugins) + 6 * strlen(dir);
  char *config = malloc(size);
  if (!config) return NULL;
  strcpy(config, CONFIG_HEAD);
  if (options->trace_file) {
    strcat(config, CONFIG_TRACE_HEAD);
    strcat(config, options->trace_file);
    strcat(config, CONFIG_TRACE_TAIL);
  }
  if (dir) {
    char *end = config + strlen(config);
    snprintf(end, size - (size_t)(end - config), SECURITY_FORMAT, plugins, dir, dir, dir, plugins,
             dir, dir, dir, plugins);
  }
  strcat(config, CONFIG_TAIL);
  return config;
}

/* The Fast DDS side sends plain XCDR1 (fastcdr 1.0); say so rather than rely on defaults. */
static void set_common_reader_qos(dds_qos_t *qos) {
  static const dds_data_representation_id_t xcdr1[] = {DDS_DATA_REPRESENTATION_XCDR1};
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, LIVELINESS_LEASE);
  dds_qset_data_representation(qos, 1, xcdr1);
}

static dds_entity_t create_reader(dds_entity_t participant, const dds_topic_descriptor_t *type,
                                  const char *topic_name, const char **partitions,
                                  uint32_t partition_count, dds_reliability_kind_t reliability,
                                  dds_durability_kind_t durability, char *why, size_t why_size) {
  dds_entity_t subscriber = participant;
  if (partition_count > 0) {
    dds_qos_t *subscriber_qos = dds_create_qos();
    dds_qset_partition(subscriber_qos, partition_count, partitions);
    subscriber = dds_create_subscriber(participant, subscriber_qos, NULL);
    dds_delete_qos(subscriber_qos);
    if (subscriber < 0) {
      snprintf(why, why_size, "could not create the subscriber of %s: %s", topic_name,
               dds_strretcode(subscriber));
      return subscriber;
    }
  }
  const dds_entity_t topic = dds_create_topic(participant, type, topic_name, NULL, NULL);
  if (topic < 0) {
    snprintf(why, why_size, "could not create topic %s: %s", topic_name, dds_strretcode(topic));
    return topic;
  }
  dds_qos_t *qos = dds_create_qos();
  set_common_reader_qos(qos);
  dds_qset_reliability(qos, reliability, DDS_SECS(1));
  dds_qset_durability(qos, durability);
  const dds_entity_t reader = dds_create_reader(subscriber, topic, qos, NULL);
  dds_delete_qos(qos);
  if (reader < 0) {
    snprintf(why, why_size, "could not create the reader of %s: %s", topic_name,
             dds_strretcode(reader));
  }
  return reader;
}

static bool create_entities(const struct options *options, struct entities *dds, char *why,
                            size_t why_size) {
  char *config = build_config(options);
  if (!config) {
    snprintf(why, why_size, "out of memory");
    return false;
  }
  dds->domain = dds_create_domain((dds_domainid_t)options->domain, config);
  free(config);
  if (dds->domain < 0) {
    snprintf(why, why_size, "could not create Cyclone DDS domain %ld: %s", options->domain,
             dds_strretcode(dds->domain));
    return false;
  }
  /* The fourlegs processes list their peers by participant name (PID_ENTITY_NAME), and lose
   * a silent one after its lease, 1 s as their own. */
  dds_qos_t *participant_qos = dds_create_qos();
  dds_qset_entity_name(participant_qos, PROGRAM);
  dds_qset_liveliness(participant_qos, DDS_LIVELINESS_AUTOMATIC, LIVELINESS_LEASE);
  dds->participant = dds_create_participant((dds_domainid_t)options->domain, participant_qos, NULL);
  dds_delete_qos(participant_qos);
  if (dds->participant < 0) {
    snprintf(why, why_size, "could not create a participant on domain %ld: %s (is loopback up?)",
             options->domain, dds_strretcode(dds->participant));
    return false;
  }
  /* team_comms/qos.cpp: gc/state reliable, transient-local, keep-last 1, default partition;
   * team/message best-effort, volatile, keep-last 1 per key, one partition per team. */
  dds->state_reader = create_reader(dds->participant, &fourlegs_GameState_desc, "gc/state", NULL, 0,
                                    DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_TRANSIENT_LOCAL, why,
                                    why_size);
  if (dds->state_reader < 0) return false;
  const char *team_partitions[] = {"team_blue", "team_red"};
  dds->team_reader = create_reader(dds->participant, &fourlegs_TeamMessage_desc, "team/message",
                                   team_partitions, 2, DDS_RELIABILITY_BEST_EFFORT,
                                   DDS_DURABILITY_VOLATILE, why, why_size);
  if (dds->team_reader < 0) return false;

  dds->waitset = dds_create_waitset(dds->participant);
  if (dds->waitset < 0) {
    snprintf(why, why_size, "could not create the waitset: %s", dds_strretcode(dds->waitset));
    return false;
  }
  const dds_entity_t readers[] = {dds->state_reader, dds->team_reader};
  for (size_t i = 0; i < 2; ++i) {
    const dds_entity_t condition = dds_create_readcondition(readers[i], DDS_ANY_STATE);
    const dds_return_t rc =
        condition < 0 ? condition : dds_waitset_attach(dds->waitset, condition, readers[i]);
    if (rc < 0) {
      snprintf(why, why_size, "could not wait on the readers: %s", dds_strretcode(rc));
      return false;
    }
  }
  return true;
}

int main(int argc, char **argv) {
  struct options options;
  const int parsed = parse_arguments(argc, argv, &options);
  if (parsed >= 0) return parsed;

  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);

  struct entities dds = {0};
  struct progress progress = {0};
  char why[512] = "";
  int status = EXIT_CHECK_FAILED;
  if (!create_entities(&options, &dds, why, sizeof why)) {
    fprintf(stderr, PROGRAM ": %s\n", why);
  } else {
    const dds_time_t deadline = dds_time() + DDS_SECS(options.timeout_s);
    bool valid = true;
    while (valid && !finished(&options, &progress) && !interrupted && dds_time() < deadline) {
      dds_waitset_wait(dds.waitset, NULL, 0, WAIT_SLICE);
      valid = drain_game_states(dds.state_reader, &options, &progress, why, sizeof why) &&
              drain_team_messages(dds.team_reader, &options, &progress, why, sizeof why);
    }
    if (!valid) {
      fprintf(stderr, PROGRAM ": %s\n", why);
    } else if (finished(&options, &progress)) {
      print_summary(&options, &progress);
      status = EXIT_PASSED;
    } else {
      char reason[64];
      if (interrupted) {
        snprintf(reason, sizeof reason, "interrupted");
      } else {
        snprintf(reason, sizeof reason, "timed out after %ld s", options.timeout_s);
      }
      report_missing(&options, &progress, &dds, reason);
    }
  }
  /* The participant takes its topics, subscribers, readers, conditions and waitset along. */
  if (dds.participant > 0) dds_delete(dds.participant);
  if (dds.domain > 0) dds_delete(dds.domain);
  return status;
}
