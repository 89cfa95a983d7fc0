#include <fourlegs/game_controller/script.hpp>

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace fourlegs::game_controller::script {
namespace {

Command parse_ok(std::string_view line) {
  auto result = parse_command(line);
  if (auto* error = std::get_if<ParseError>(&result)) {
    ADD_FAILURE() << "'" << line << "': " << error->to_string();
    return NetHeal{};
  }
  return std::get<Command>(result);
}

template <typename T>
T parse_as(std::string_view line) {
  Command command = parse_ok(line);
  const T* typed = std::get_if<T>(&command);
  if (!typed) {
    ADD_FAILURE() << "'" << line << "' parsed as another command: " << to_string(command);
    return T{};
  }
  return *typed;
}

ParseError parse_error(std::string_view line) {
  auto result = parse_command(line);
  if (auto* command = std::get_if<Command>(&result)) {
    ADD_FAILURE() << "'" << line << "' parsed: " << to_string(*command);
    return {};
  }
  return std::get<ParseError>(result);
}

std::vector<ParseError> script_errors(std::string_view text) {
  auto result = parse_script(text, "game.gcs");
  if (std::holds_alternative<Script>(result)) {
    ADD_FAILURE() << "script parsed:\n" << text;
    return {};
  }
  return std::get<std::vector<ParseError>>(result);
}

Script script_ok(std::string_view text) {
  auto result = parse_script(text, "game.gcs");
  if (auto* errors = std::get_if<std::vector<ParseError>>(&result)) {
    for (const auto& error : *errors) ADD_FAILURE() << error.to_string();
    return {};
  }
  return std::get<Script>(result);
}

Command without_line(Command command) {
  std::visit([](auto& c) { c.line = 0; }, command);
  return command;
}

// ---- Every command -------------------------------------------------------------------------

TEST(ScriptParse, StateChanges) {
  EXPECT_EQ(parse_as<SetState>("initial").state, Phase::Initial);
  EXPECT_EQ(parse_as<SetState>("ready").state, Phase::Ready);
  EXPECT_EQ(parse_as<SetState>("set").state, Phase::Set);
  EXPECT_EQ(parse_as<SetState>("play").state, Phase::Playing);
  EXPECT_EQ(parse_as<SetState>("playing").state, Phase::Playing);
  EXPECT_EQ(parse_as<SetState>("finish").state, Phase::Finished);
  EXPECT_EQ(parse_as<SetState>("  play   # go").state, Phase::Playing);
}

TEST(ScriptParse, KickoffAndGoal) {
  EXPECT_EQ(parse_as<Kickoff>("kickoff red").team, Team::Red);
  EXPECT_EQ(parse_as<Goal>("goal blue").team, Team::Blue);
  EXPECT_EQ(parse_as<Goal>("goal RED").team, Team::Red);
}

TEST(ScriptParse, BallOutAndPlace) {
  const auto out = parse_as<BallOut>("ball out by red");
  EXPECT_EQ(out.by, Team::Red);
  EXPECT_FALSE(out.exit);
  const auto at = parse_as<BallOut>("ball out by blue at 270 -95.5");
  EXPECT_EQ(at.by, Team::Blue);
  ASSERT_TRUE(at.exit);
  EXPECT_EQ(*at.exit, (Point{270, -95.5}));
  EXPECT_EQ(parse_as<PlaceBall>("place ball -10 +20").position, (Point{-10, 20}));
}

TEST(ScriptParse, Penalties) {
  const auto p = parse_as<Penalise>("penalise blue 3 ball_holding");
  EXPECT_EQ(p.robot, (RobotId{Team::Blue, 3}));
  EXPECT_EQ(p.penalty, Penalty::BallHolding);
  for (Penalty penalty : league::kAllPenalties) {
    if (penalty == Penalty::None) continue;
    const std::string line = "penalise red 4 " + std::string(league::penalty_name(penalty));
    EXPECT_EQ(parse_as<Penalise>(line).penalty, penalty) << line;
  }
  EXPECT_EQ(parse_as<Penalise>("penalize red 1 REQ_FOR_PICKUP").penalty, Penalty::ReqForPickup);
  EXPECT_EQ(parse_as<Unpenalise>("unpenalise red 2").robot, (RobotId{Team::Red, 2}));
  // Whoever attacks when the command runs.
  const auto attacker = parse_as<Penalise>("penalise red attacker illegal_defender");
  EXPECT_TRUE(attacker.the_attacker);
  EXPECT_EQ(attacker.robot.team, Team::Red);
  EXPECT_EQ(attacker.penalty, Penalty::IllegalDefender);
  EXPECT_FALSE(p.the_attacker);
}

TEST(ScriptParse, Formation) {
  const auto named = parse_as<Formation>("formation blue supporter_defender");
  EXPECT_EQ(named.team, Team::Blue);
  EXPECT_EQ(named.formation, (std::variant<int, std::string>{std::string("supporter_defender")}));
  EXPECT_EQ(parse_as<Formation>("formation red 2").formation, (std::variant<int, std::string>{2}));
  EXPECT_EQ(parse_as<Formation>("formation red Striker_Defender").formation,
            (std::variant<int, std::string>{std::string("striker_defender")}));
}

TEST(ScriptParse, NetFaults) {
  const auto all = parse_as<NetLoss>("net loss 0.3");
  EXPECT_DOUBLE_EQ(all.probability, 0.3);
  EXPECT_FALSE(all.links.from);
  EXPECT_FALSE(all.links.to);

  const auto team = parse_as<NetLoss>("net loss 0.5 team blue");
  const RobotSet blue{{RobotGroup{Team::Blue, {}}}};
  EXPECT_EQ(team.links.from, blue);
  EXPECT_EQ(team.links.to, blue);

  const auto directed = parse_as<NetLoss>("net loss 1 from blue 2 to red");
  EXPECT_EQ(directed.links.from, (RobotSet{{RobotGroup{Team::Blue, {2}}}}));
  EXPECT_EQ(directed.links.to, (RobotSet{{RobotGroup{Team::Red, {}}}}));

  const auto sets = parse_as<NetDuplicate>("net duplicate 0.1 to blue 1 2, red 3");
  EXPECT_DOUBLE_EQ(sets.probability, 0.1);
  EXPECT_EQ(sets.links.to, (RobotSet{{RobotGroup{Team::Blue, {1, 2}}, RobotGroup{Team::Red, {3}}}}));

  const auto delay = parse_as<NetDelay>("net delay 50ms jitter 10ms");
  EXPECT_EQ(delay.delay, Duration{50});
  EXPECT_EQ(delay.jitter, Duration{10});
  EXPECT_EQ(parse_as<NetDelay>("net delay 1.5s from red").delay, Duration{1500});

  const auto isolate = parse_as<NetPartition>("net partition blue 2 from blue");
  EXPECT_EQ(isolate.a, (RobotSet{{RobotGroup{Team::Blue, {2}}}}));
  EXPECT_EQ(isolate.b, blue);
  const auto teams = parse_as<NetPartition>("net partition blue from red");
  EXPECT_EQ(teams.a, blue);
  EXPECT_EQ(teams.b, (RobotSet{{RobotGroup{Team::Red, {}}}}));

  parse_as<NetHeal>("net heal");
}

TEST(ScriptParse, ProcessControl) {
  const auto kill = parse_as<Kill>("kill blue 2");
  EXPECT_EQ(kill.target.kind, ProcessTarget::Kind::Robot);
  EXPECT_EQ(kill.target.robot, (RobotId{Team::Blue, 2}));
  EXPECT_EQ(parse_as<Restart>("restart red 4").target.robot, (RobotId{Team::Red, 4}));
  EXPECT_EQ(parse_as<Kill>("kill controller").target.kind, ProcessTarget::Kind::Controller);
  EXPECT_EQ(parse_as<Restart>("restart controller").target.kind, ProcessTarget::Kind::Controller);
  EXPECT_EQ(parse_as<Kill>("kill sim").target.kind, ProcessTarget::Kind::Simulator);
  EXPECT_EQ(parse_as<StallSim>("stall sim 1s").duration, Duration{1000});
}

TEST(ScriptParse, Durations) {
  EXPECT_EQ(parse_as<StallSim>("stall sim 2s").duration, Duration{2000});
  EXPECT_EQ(parse_as<StallSim>("stall sim 1500ms").duration, Duration{1500});
  EXPECT_EQ(parse_as<StallSim>("stall sim 0:30").duration, Duration{30000});
  EXPECT_EQ(parse_as<StallSim>("stall sim 1:05.5").duration, Duration{65500});
  EXPECT_EQ(parse_as<StallSim>("stall sim 0.25s").duration, Duration{250});
  EXPECT_EQ(parse_as<StallSim>("stall sim 0s").duration, Duration{0});
}

Comparison single(const Condition& condition) {
  EXPECT_EQ(condition.kind, Condition::Kind::Compare);
  return condition.compare;
}

TEST(ScriptParse, Conditions) {
  auto c = single(parse_as<Expect>("expect role of blue 3 is attacker within 2s").condition);
  EXPECT_EQ(c.quantity, (Quantity{QuantityKind::Role, Team::Blue, 3}));
  EXPECT_EQ(c.op, CompareOp::Eq);
  EXPECT_EQ(c.value, Value{Role::Attacker});

  c = single(parse_as<Expect>("expect role of red 1 is not goalie within 2s").condition);
  EXPECT_EQ(c.op, CompareOp::Ne);
  EXPECT_EQ(c.value, Value{Role::Goalie});

  const char* ops[] = {"==", "!=", "<", "<=", ">", ">="};
  const CompareOp expected[] = {CompareOp::Eq, CompareOp::Ne, CompareOp::Lt,
                                CompareOp::Le, CompareOp::Gt, CompareOp::Ge};
  for (int i = 0; i < 6; ++i) {
    c = single(parse_as<Expect>(std::string("expect attackers of blue ") + ops[i] + " 1 within 5s").condition);
    EXPECT_EQ(c.quantity, (Quantity{QuantityKind::Attackers, Team::Blue, std::nullopt}));
    EXPECT_EQ(c.op, expected[i]);
    EXPECT_EQ(c.value, Value{1.0});
  }

  c = single(parse_as<Expect>("expect score blue == 2 within 1s").condition);
  EXPECT_EQ(c.quantity, (Quantity{QuantityKind::Score, Team::Blue, std::nullopt}));
  c = single(parse_as<Expect>("expect score of red >= 1 within 1s").condition);
  EXPECT_EQ(c.quantity, (Quantity{QuantityKind::Score, Team::Red, std::nullopt}));
  c = single(parse_as<Expect>("expect score is 1-0 within 1s").condition);
  EXPECT_EQ(c.quantity, (Quantity{QuantityKind::Score, std::nullopt, std::nullopt}));
  EXPECT_EQ(c.value, Value{(ScoreLine{1, 0})});

  c = single(parse_as<Expect>("expect penalty of red 2 is ball_holding within 1s").condition);
  EXPECT_EQ(c.value, Value{Penalty::BallHolding});
  c = single(parse_as<Expect>("expect penalty of red 2 is none within 1s").condition);
  EXPECT_EQ(c.value, Value{Penalty::None});

  c = single(parse_as<Expect>("expect lost_ball of blue 4 within 1s").condition);
  EXPECT_EQ(c.op, CompareOp::Truthy);
  EXPECT_EQ(c.quantity, (Quantity{QuantityKind::LostBall, Team::Blue, 4}));
  const auto negated = parse_as<Expect>("expect not lost_ball of blue 4 within 1s").condition;
  ASSERT_EQ(negated.kind, Condition::Kind::Not);
  EXPECT_EQ(negated.operands.at(0).compare.quantity.kind, script::QuantityKind::LostBall);

  c = single(parse_as<Expect>("expect state is playing within 1s").condition);
  EXPECT_EQ(c.value, Value{Phase::Playing});
  c = single(parse_as<Expect>("expect state of blue 2 is playing within 1s").condition);
  EXPECT_EQ(c.quantity, (Quantity{QuantityKind::State, Team::Blue, 2}));
  c = single(parse_as<Expect>("expect half is second within 1s").condition);
  EXPECT_EQ(c.value, Value{Half::Second});
  c = single(parse_as<Expect>("expect seconds remaining <= 10 within 1s").condition);
  EXPECT_EQ(c.quantity.kind, script::QuantityKind::SecondsRemaining);
  EXPECT_EQ(c.op, CompareOp::Le);
  c = single(parse_as<Expect>("expect wireless_down of blue 2 within 2s").condition);
  EXPECT_EQ(c.quantity, (Quantity{QuantityKind::WirelessDown, Team::Blue, 2}));
  c = single(parse_as<Expect>("expect missing of blue 3 is blue 2 within 2s").condition);
  EXPECT_EQ(c.value, Value{(std::vector<RobotId>{{Team::Blue, 2}})});
  c = single(parse_as<Expect>("expect missing of blue 3 is none within 2s").condition);
  EXPECT_EQ(c.value, Value{std::vector<RobotId>{}});
  c = single(parse_as<Expect>("expect kickoff is red within 2s").condition);
  EXPECT_EQ(c.value, Value{Team::Red});
}

TEST(ScriptParse, EveryQuantityKindHasItsRowAndParsesBackToItself) {
  ASSERT_EQ(quantities().size(), static_cast<std::size_t>(kQuantityKinds));
  for (int k = 0; k < kQuantityKinds; ++k) {
    const auto kind = static_cast<QuantityKind>(k);
    const QuantityInfo& info = quantity_info(kind);
    EXPECT_EQ(info.kind, kind);
    ASSERT_NE(find_quantity(info.name), nullptr) << info.name;
    EXPECT_EQ(find_quantity(info.name)->kind, kind) << info.name;
    // A condition on it, in the form its arguments and type take, parses to this kind.
    std::string text = info.name == "seconds_remaining" ? "seconds remaining" : std::string(info.name);
    switch (info.args) {
      case QuantityArgs::None: break;
      case QuantityArgs::Team: text += " of blue"; break;
      case QuantityArgs::Robot:
      case QuantityArgs::OptionalRobot: text += " of blue 2"; break;
    }
    switch (info.type) {
      case ValueType::Bool: break;
      case ValueType::Number: text += " >= 0"; break;
      case ValueType::Role: text += " is attacker"; break;
      case ValueType::Penalty: text += " is none"; break;
      case ValueType::State: text += " is playing"; break;
      case ValueType::Half: text += " is first"; break;
      case ValueType::Team: text += " is blue"; break;
      case ValueType::Score: text += " is 0-0"; break;
      case ValueType::Robots: text += " is none"; break;
    }
    const Comparison c = single(parse_as<Expect>("expect " + text + " within 1s").condition);
    EXPECT_EQ(c.quantity.kind, kind) << text;
  }
}

TEST(ScriptParse, ConditionCombinations) {
  const auto e =
      parse_as<Expect>("expect attackers of blue == 1 and role of blue 1 is goalie or not state is playing within 3s");
  ASSERT_EQ(e.condition.kind, Condition::Kind::Or);
  ASSERT_EQ(e.condition.operands.size(), 2u);
  EXPECT_EQ(e.condition.operands[0].kind, Condition::Kind::And);
  EXPECT_EQ(e.condition.operands[0].operands.size(), 2u);
  EXPECT_EQ(e.condition.operands[1].kind, Condition::Kind::Not);

  const auto grouped = parse_as<WaitUntil>("wait until (score blue == 1 or score red == 1) and half is first");
  ASSERT_EQ(grouped.condition.kind, Condition::Kind::And);
  EXPECT_EQ(grouped.condition.operands[0].kind, Condition::Kind::Or);
  EXPECT_FALSE(grouped.within);
}

TEST(ScriptParse, WaitExpectMeasure) {
  const auto wait = parse_as<WaitUntil>("wait until state is playing within 0:30");
  ASSERT_TRUE(wait.within);
  EXPECT_EQ(*wait.within, Duration{30000});

  const auto labelled = parse_as<Expect>(R"(expect "one attacker" attackers of blue == 1 within 5s)");
  EXPECT_EQ(labelled.label, "one attacker");
  EXPECT_EQ(labelled.within, Duration{5000});
  EXPECT_FALSE(parse_as<Expect>("expect attackers of blue == 1 within 5s").label);
  EXPECT_EQ(parse_as<Expect>(R"(expect "say \"hi\" \\" half is first within 1s)").label, "say \"hi\" \\");

  const auto measure = parse_as<Measure>(R"(measure "one attacker" attackers of blue == 1 for 60s min 0.8)");
  EXPECT_EQ(measure.label, "one attacker");
  EXPECT_EQ(measure.duration, Duration{60000});
  EXPECT_EQ(measure.min_fraction, 0.8);
}

TEST(ScriptParse, TimePrefixes) {
  const Script script = script_ok(
      "# a comment\n"
      "\n"
      "at 0 initial\n"
      "at 1:30 goal blue\n"
      "after 5 goal red\n"
      "after 1500ms play\n"
      "at 100 set\n"
      "at 100.5 play\n"
      "finish\n");
  ASSERT_EQ(script.commands.size(), 7u);
  EXPECT_EQ(script.file, "game.gcs");
  EXPECT_EQ(script.commands[0].line, 3);
  EXPECT_EQ(script.commands[0].at, (Time{Time::Kind::At, Duration{0}}));
  EXPECT_EQ(script.commands[1].at, (Time{Time::Kind::At, Duration{90000}}));
  EXPECT_EQ(script.commands[2].at, (Time{Time::Kind::After, Duration{5000}}));
  EXPECT_EQ(script.commands[3].at, (Time{Time::Kind::After, Duration{1500}}));
  EXPECT_EQ(script.commands[5].at, (Time{Time::Kind::At, Duration{100500}}));
  EXPECT_FALSE(script.commands[6].at);
  EXPECT_EQ(script.commands[6].line, 9);
  EXPECT_EQ(line_of(script.commands[6].command), 9);
}

TEST(ScriptParse, WindowsLineEndingsAndEmptyScript) {
  EXPECT_EQ(script_ok("initial\r\nready\r\n").commands.size(), 2u);
  EXPECT_TRUE(script_ok("").commands.empty());
  EXPECT_TRUE(script_ok("\n\n# only comments\n").commands.empty());
}

// ---- Round trip ----------------------------------------------------------------------------

TEST(ScriptRoundTrip, EveryCommandPrintsBackToItself) {
  const char* lines[] = {
      "initial",
      "ready",
      "set",
      "play",
      "finish",
      "kickoff red",
      "goal blue",
      "ball out by red",
      "ball out by blue at 270 -95.5",
      "place ball 0 0",
      "place ball -12.25 100",
      "penalise blue 3 ball_holding",
      "penalise red 1 req_for_pickup",
      "penalise blue attacker ball_holding",
      "unpenalise red 2",
      "formation blue supporter_defender",
      "formation red 3",
      "net loss 0.3",
      "net loss 0.3 team blue",
      "net loss 1 from blue 2 to red",
      "net loss 0 from blue 1 2, red 3 to blue",
      "net duplicate 0.1",
      "net delay 50ms",
      "net delay 2s jitter 10ms to red 4",
      "net loss 1 from controller to blue 2",
      "net partition blue 2 from blue, controller",
      "net partition blue 2 from blue",
      "net partition blue from red",
      "net partition blue 1 2, red 1 from blue 3 4",
      "net heal",
      "kill blue 2",
      "restart blue 2",
      "kill controller",
      "restart controller",
      "kill sim",
      "stall sim 1s",
      "stall sim 1250ms",
      "wait until state is playing",
      "wait until half is second within 30s",
      "expect role of blue 3 is attacker within 2s",
      "expect role of blue 3 is not goalie within 2s",
      "expect \"one attacker\" attackers of blue == 1 within 5s",
      "expect \"q\\\"uote\" supporters of red != 0 within 5s",
      "expect score blue == 2 within 1s",
      "expect score is 1-0 within 1s",
      "expect penalty of red 2 is ball_holding within 1s",
      "expect penalty of red 2 is none within 1s",
      "expect lost_ball of blue 4 within 1s",
      "expect not lost_ball of blue 4 within 1s",
      "expect state is playing within 1s",
      "expect state of red 3 is set within 1s",
      "expect half is second within 1s",
      "expect seconds remaining <= 10 within 1s",
      "expect seconds remaining > 0.5 within 1s",
      "expect wireless_down of blue 2 within 2s",
      "expect missing of blue 3 is blue 2 within 1500ms",
      "expect missing of blue 3 is blue 2, blue 4 within 1500ms",
      "expect missing of blue 3 is none within 1s",
      "expect alive of red 1 within 1s",
      "expect kickoff is blue within 1s",
      "expect attackers of blue == 1 and defenders of blue >= 1 or goalies of blue < 2 within 3s",
      "expect (attackers of blue == 1 or attackers of red == 1) and not (half is first and state is set) within 3s",
      "expect attackers of blue == 1 and (defenders of blue == 1 and goalies of blue == 1) within 3s",
      "expect not not lost_ball of red 1 within 3s",
      "measure \"one attacker\" attackers of blue == 1 for 60s",
      "measure \"one attacker\" attackers of blue == 1 for 1:00 min 0.75",
  };
  for (const char* line : lines) {
    auto first = parse_command(line);
    ASSERT_TRUE(std::holds_alternative<Command>(first)) << line << ": " << std::get<ParseError>(first).to_string();
    const std::string printed = to_string(std::get<Command>(first));
    auto second = parse_command(printed);
    ASSERT_TRUE(std::holds_alternative<Command>(second)) << printed << ": " << std::get<ParseError>(second).to_string();
    EXPECT_EQ(without_line(std::get<Command>(second)), without_line(std::get<Command>(first)))
        << line << " -> " << printed;
    EXPECT_EQ(to_string(std::get<Command>(second)), printed);
  }
}

TEST(ScriptRoundTrip, CanonicalForms) {
  EXPECT_EQ(to_string(parse_ok("playing")), "play");
  EXPECT_EQ(to_string(parse_ok("net loss 0.5 team red")), "net loss 0.5 from red to red");
  EXPECT_EQ(to_string(parse_ok("expect attackers of blue is 1 within 1:30")),
            "expect attackers of blue == 1 within 90s");
  EXPECT_EQ(to_string(parse_ok("stall sim 0:01.5")), "stall sim 1500ms");
  EXPECT_EQ(to_string(parse_ok("expect score of blue == 1 within 1s")), "expect score blue == 1 within 1s");
}

TEST(ScriptRoundTrip, WholeScript) {
  const std::string text =
      "at 0:00 initial\nat 1:30 goal blue\nafter 2s goal red\nat 95.5 play\nexpect half is first within 1s\n";
  const Script script = script_ok(text);
  ASSERT_EQ(script.commands.size(), 5u);
  const std::string printed = to_string(script);
  EXPECT_EQ(printed,
            "at 0:00 initial\nat 1:30 goal blue\nafter 2s goal red\nat 95500ms play\nexpect half is first within 1s\n");
  const Script again = script_ok(printed);
  ASSERT_EQ(again.commands.size(), script.commands.size());
  for (std::size_t i = 0; i < script.commands.size(); ++i) EXPECT_EQ(again.commands[i], script.commands[i]);
}

// ---- Errors --------------------------------------------------------------------------------

void expect_error(std::string_view line, int column, std::string_view message) {
  const ParseError error = parse_error(line);
  EXPECT_EQ(error.line, 1) << line;
  EXPECT_EQ(error.column, column) << line << ": " << error.message;
  EXPECT_EQ(error.message, message) << line;
}

TEST(ScriptErrors, WrongTeam) {
  expect_error("goal green", 6, "expected a team (blue or red) after 'goal', found 'green'");
  expect_error("kickoff bleu", 9, "expected a team (blue or red) after 'kickoff', found 'bleu'; did you mean 'blue'?");
  expect_error("penalise 3 ball_holding", 10, "expected a team (blue or red) after 'penalise', found '3'");
  expect_error(
      "net loss 0.1 from green", 19,
      "expected a team (blue or red, optionally with player numbers) or 'controller' after 'from', found 'green'");
}

TEST(ScriptErrors, MissingArgument) {
  expect_error("goal", 5, "expected a team (blue or red) after 'goal', found end of line");
  expect_error("penalise blue", 14, "expected a player number (1 to 4) after 'blue', found end of line");
  expect_error("penalise blue 3", 16,
               "expected a penalty (ball_holding, goalie_pushing, player_pushing, illegal_defender, illegal_defense, "
               "obstruction, req_for_pickup, leaving or damage) after '3', found end of line");
  expect_error("ball out blue", 10, "expected 'by' after 'out', found 'blue'");
  expect_error("place ball 10", 14, "expected a y coordinate in cm after '10', found end of line");
  expect_error("stall sim", 10, "expected a duration (e.g. 2s, 1500ms, 0:30) after 'sim', found end of line");
  expect_error("expect attackers of blue == 1", 30, "expected 'within' after the condition, found end of line");
  expect_error("expect within 2s", 8,
               "expected a condition (a quantity: role, attackers, supporters, strikers, defenders, goalies, score, "
               "penalty, lost_ball, wireless_down, alive, missing, state, half, seconds_remaining, kickoff or "
               "seconds) after 'expect', found 'within'");
  expect_error("wait until", 11,
               "expected a condition (e.g. 'role of blue 3 is attacker') after 'until', found end of line");
  expect_error("expect role of blue 3 within 2s", 23,
               "expected a comparison ('is', '==', '!=', '<', '<=', '>' or '>=') after '3', found 'within'");
  expect_error(
      "kill", 5,
      "expected a robot (blue or red and a player 1 to 4), 'controller' or 'sim' after 'kill', found end of line");
  expect_error("net", 4,
               "expected a network fault (loss, delay, duplicate, partition or heal) after 'net', found end of line");
  expect_error("net partition blue 2", 21, "expected 'from' after '2', found end of line");
  expect_error("measure attackers of blue == 1 for 5s", 9,
               "expected a label in quotes (e.g. \"one attacker\") after 'measure', found 'attackers'");
}

TEST(ScriptErrors, BadNumbers) {
  expect_error("penalise blue 5 ball_holding", 15, "bad player number '5': players are numbered 1 to 4");
  expect_error("kill red 0", 10, "bad player number '0': players are numbered 1 to 4");
  expect_error("unpenalise red 2.5", 16, "bad player number '2.5': players are numbered 1 to 4");
  expect_error("net loss 1.5", 10, "bad loss probability '1.5': it must be from 0 to 1");
  expect_error("net loss -0.1", 10, "bad loss probability '-0.1': it must be from 0 to 1");
  expect_error("net duplicate 2", 15, "bad duplication probability '2': it must be from 0 to 1");
  expect_error("place ball 1x 2", 12, "bad number '1x': expected an x coordinate in cm");
  expect_error("place ball 1e9 2", 12, "bad number '1e9': expected an x coordinate in cm");
  expect_error("formation blue -1", 16, "bad formation number '-1': expected a whole number from 0 to 1000");
  expect_error("formation blue strikr_defender", 16,
               "expected a formation (supporter_defender or striker_defender) or a formation number after 'blue', "
               "found 'strikr_defender'; did you mean 'striker_defender'?");
  expect_error("expect score is 1:0 within 1s", 17, "bad score '1:0': expected a score blue-red (e.g. 1-0)");
  expect_error("measure \"x\" half is first for 1s min 1.2", 38, "bad fraction '1.2': it must be from 0 to 1");
}

TEST(ScriptErrors, UnknownCommandSuggestsNearest) {
  expect_error("gaol blue", 1, "unknown command 'gaol'; did you mean 'goal'?");
  expect_error("penalse blue 3 ball_holding", 1, "unknown command 'penalse'; did you mean 'penalise'?");
  expect_error("exepct state is playing within 1s", 1, "unknown command 'exepct'; did you mean 'expect'?");
  expect_error("restrat blue 2", 1, "unknown command 'restrat'; did you mean 'restart'?");
  expect_error("xyzzy", 1, "unknown command 'xyzzy'");
  expect_error("net los 0.3", 5,
               "expected a network fault (loss, delay, duplicate, partition or heal) after 'net', found 'los'; did you "
               "mean 'loss'?");
  expect_error("penalise blue 3 ball_holdin", 17,
               "expected a penalty (ball_holding, goalie_pushing, player_pushing, illegal_defender, illegal_defense, "
               "obstruction, req_for_pickup, leaving or damage) after '3', found 'ball_holdin'; did you mean "
               "'ball_holding'?");
  expect_error(
      "expect role of blue 3 is atacker within 1s", 26,
      "expected a role (attacker, supporter, striker, defender or goalie) after 'is', found 'atacker'; did you "
      "mean 'attacker'?");
  expect_error("expect attackers of blue == 1 withn 5s", 31,
               "expected 'within' after the condition, found 'withn'; did you mean 'within'?");
  expect_error("expect atackers of blue == 1 within 5s", 8,
               "expected a condition (a quantity: role, attackers, supporters, strikers, defenders, goalies, score, "
               "penalty, lost_ball, wireless_down, alive, missing, state, half, seconds_remaining, kickoff or "
               "seconds) after 'expect', found 'atackers'; did you mean 'attackers'?");
  expect_error("penalise blue 3 none", 17, "'none' is not a penalty to give; write 'unpenalise blue 3'");
}

TEST(ScriptErrors, BadDurations) {
  expect_error("stall sim 1", 11,
               "bad duration '1': expected a duration (e.g. 2s, 1500ms, 0:30); a duration needs a unit");
  expect_error("stall sim 2h", 11, "bad duration '2h': expected a duration (e.g. 2s, 1500ms, 0:30)");
  expect_error("stall sim -1s", 11, "bad duration '-1s': expected a duration (e.g. 2s, 1500ms, 0:30)");
  expect_error("stall sim 1:75", 11, "bad duration '1:75': expected a duration (e.g. 2s, 1500ms, 0:30)");
  expect_error("stall sim 1:5", 11, "bad duration '1:5': expected a duration (e.g. 2s, 1500ms, 0:30)");
  expect_error("net delay 50 jitter 10ms", 11,
               "bad duration '50': expected a duration (e.g. 2s, 1500ms, 0:30); a duration needs a unit");
  expect_error("expect half is first within soon", 29,
               "expected a duration (e.g. 2s, 1500ms, 0:30) after 'within', found 'soon'");
  expect_error("stall sim 99999999s", 11, "bad duration '99999999s': expected a duration (e.g. 2s, 1500ms, 0:30)");
}

TEST(ScriptErrors, TrailingJunk) {
  expect_error("goal blue red", 11, "expected end of line after 'blue', found 'red'");
  expect_error("net heal now", 10, "expected end of line after 'heal', found 'now'");
  expect_error("initial 3", 9, "expected end of line after 'initial', found '3'");
  expect_error("expect half is first within 1s extra", 32, "expected end of line after '1s', found 'extra'");
}

TEST(ScriptErrors, ComparisonsAndConditions) {
  expect_error("expect role of blue 3 < attacker within 1s", 23,
               "'<' cannot compare 'role'; use 'is', 'is not', '==' or '!='");
  expect_error(
      "expect lost_ball of blue 4 is true within 1s", 28,
      "'lost_ball' is true or false and takes no comparison: write 'lost_ball of ...' or 'not lost_ball of ...'");
  expect_error("expect (half is first within 1s", 23, "expected ')' or 'and' / 'or' after 'first', found 'within'");
  expect_error("expect half = first within 1s", 13, "unexpected '='; did you mean '=='?");
  expect_error("expect role blue 3 is attacker within 1s", 13, "expected 'of' after 'role', found 'blue'");
  expect_error("net loss 0.1 from blue from red", 24, "'from' is given twice");
  expect_error("net loss 0.1 team blue to red", 24, "'to' cannot be combined with 'team'");
  expect_error("net loss 0.1 from blue team red", 24, "'team' cannot be combined with 'from' or 'to'");
}

TEST(ScriptErrors, LexicalErrors) {
  expect_error("expect \"open half is first within 1s", 8, "unterminated string (a '\"' opened here is never closed)");
  expect_error("goal blue $", 11, "unexpected character '$'");
  expect_error(std::string_view("goal \0blue", 10), 6, "unexpected character '\\x00'");
  expect_error("goal bl\xc3\xbc", 8, "unexpected character '\\xc3'");
  expect_error("expect \"a\\n\" half is first within 1s", 10,
               "unknown escape in a string (only \\\" and \\\\ are allowed)");
  expect_error("", 1, "expected a command, found end of line");
  expect_error("goal   # who?", 8, "expected a team (blue or red) after 'goal', found end of line");
  expect_error("# just a comment", 1, "expected a command, found end of line");
  expect_error("at 1:30 goal blue", 1, "a console command takes no time ('at' or 'after'): it runs at once");
  expect_error("goal blue at 1:30", 11, "expected end of line after 'blue', found 'at'");
  expect_error("ball out by blue at 1:30", 21, "bad number '1:30': expected an x coordinate in cm");
}

TEST(ScriptErrors, TimePrefixes) {
  const auto timed = parse_timed_command("at 1:30 goal blue");
  ASSERT_TRUE(std::holds_alternative<TimedCommand>(timed));
  EXPECT_EQ(std::get<TimedCommand>(timed).at, (Time{Time::Kind::At, Duration{90000}}));

  auto errors = script_errors("at soon goal blue\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].to_string(),
            "game.gcs:1:4: expected a game time (e.g. 1:30, 90 or 90s) after 'at', found 'soon'");
  errors = script_errors("after -2 goal blue\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].to_string(),
            "game.gcs:1:7: bad time '-2' after 'after': expected a duration (e.g. 5, 2s, 1500ms, 0:30)");
  errors = script_errors("at 1:30\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].to_string(), "game.gcs:1:8: expected a command after '1:30', found end of line");
  errors = script_errors("goal blue after 2\n");
  EXPECT_EQ(errors.at(0).to_string(), "game.gcs:1:11: expected end of line after 'blue', found 'after'");
  errors = script_errors("kickoff blue\nplay after 2\n");
  EXPECT_EQ(errors.at(0).line, 2);
}

TEST(ScriptErrors, OutOfOrderTimes) {
  auto errors = script_errors("initial\nat 1:30 goal blue\n\nat 1:00 goal red\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].to_string(),
            "game.gcs:4:1: time 'at 1:00' is earlier than 1:30, the time of line 2; times must not go back");

  // `after` moves the earliest time on.
  errors = script_errors("at 1:30 goal blue\nafter 2s goal red\n  at 1500ms initial\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].to_string(),
            "game.gcs:3:3: time 'at 1500ms' is earlier than 1:32, the time of line 2; times must not go back");

  // Equal times are allowed.
  EXPECT_EQ(script_ok("at 10 ready\nat 10 set\nat 0:10 play\n").commands.size(), 3u);
}

TEST(ScriptErrors, EveryErrorIsReported) {
  const auto errors = script_errors(
      "initial\n"
      "goal green\n"
      "# fine\n"
      "penalise blue 9 ball_holding\n"
      "play\n"
      "gaol red\n"
      "at 5 set\n"
      "at 4 ready\n"
      "net loss 2\n");
  ASSERT_EQ(errors.size(), 5u);
  EXPECT_EQ(errors[0].to_string(), "game.gcs:2:6: expected a team (blue or red) after 'goal', found 'green'");
  EXPECT_EQ(errors[1].to_string(), "game.gcs:4:15: bad player number '9': players are numbered 1 to 4");
  EXPECT_EQ(errors[2].to_string(), "game.gcs:6:1: unknown command 'gaol'; did you mean 'goal'?");
  EXPECT_EQ(errors[3].to_string(),
            "game.gcs:8:1: time 'at 0:04' is earlier than 0:05, the time of line 7; times must not go back");
  EXPECT_EQ(errors[4].to_string(), "game.gcs:9:10: bad loss probability '2': it must be from 0 to 1");
  ParseError console{"", 3, 4, "oops"};
  EXPECT_EQ(console.to_string(), "3:4: oops");
}

// ---- Issue 8 scenarios and the docs example ---------------------------------------------------

const char* const kScenarioLoss = R"(# Issue 8 a: team-message loss; the match goes on, one attacker most of the time.
at 0 initial
after 1 ready
after 5 set
after 2 play
wait until state is playing within 30s
net loss 0.1 team blue
measure "one attacker at 10% loss" attackers of blue == 1 for 60s
net loss 0.3 team blue
measure "one attacker at 30% loss" attackers of blue == 1 for 60s
net loss 0.5 team blue
measure "one attacker at 50% loss" attackers of blue == 1 for 60s min 0.5
net heal
expect "the match goes on" state is playing within 1s
)";

const char* const kScenarioPartition = R"(# Issue 8 b: one robot partitioned from its team.
at 0 play
wait until state is playing and attackers of blue == 1 within 30s
net partition blue 2 from blue
expect "wireless-down role" wireless_down of blue 2 within 2s
expect "teammates count it missing" missing of blue 3 is blue 2 and missing of blue 4 is blue 2 within 2s
expect "no supporter with two field players" supporters of blue == 0 within 2s
net heal
expect "dynamic roles return" not wireless_down of blue 2 and attackers of blue == 1 within 1s
)";

const char* const kScenarioKills =
    R"(# Issue 8 c, d, e: kill -9 and restart an agent, the controller, stall the simulator.
at 0:00 play
at 0:20 kill blue 2
expect "teammates notice" missing of blue 3 is blue 2 within 1500ms
after 5s restart blue 2
expect "has the game state at once" state of blue 2 is playing within 1s
expect "rejoins" missing of blue 3 is none and alive of blue 2 within 5s
at 1:00 goal blue
kill controller
after 2 restart controller
expect "nothing lost" score is 1-0 and state is playing and half is first within 5s
stall sim 1s
expect "agents recover" alive of blue 1 and alive of red 1 and attackers of red == 1 within 5s
net delay 50ms jitter 10ms from red to blue 1 2
net duplicate 0.1
net heal
)";

const char* const kDocsExample =
    R"(# A short scripted game: goals, a throw-in, a penalty, a formation switch, and checks.
at 0:00 initial
after 2 ready
after 10 set
after 2 play
wait until state is playing within 30s
expect "one attacker" attackers of blue == 1 and attackers of red == 1 within 5s
expect role of blue 1 is goalie within 1s

at 0:45 ball out by red at 270 -95
place ball 0 0
at 1:00 penalise blue 3 ball_holding
expect penalty of blue 3 is ball_holding within 1s
after 30s expect penalty of blue 3 is none within 2s

at 2:00 formation blue supporter_defender
goal blue
expect score is 1-0 and kickoff is red within 1s
expect state is ready within 1s
wait until state is playing within 1:00

# Bad wireless for a minute.
net loss 0.3 team blue
net delay 50ms jitter 10ms from red to blue 1 2
measure "one attacker at 30% loss" attackers of blue == 1 for 60s min 0.5
net heal

wait until half is second within 10:00
expect "second half kick-off" kickoff is red within 1s
wait until seconds remaining <= 10
finish
)";

TEST(ScriptScenarios, DocsExampleParses) {
  const Script script = script_ok(kDocsExample);
  EXPECT_EQ(script.commands.size(), 25u);
}

TEST(ScriptScenarios, IssueEightScenariosParse) {
  for (const char* text : {kScenarioLoss, kScenarioPartition, kScenarioKills}) {
    const Script script = script_ok(text);
    EXPECT_FALSE(script.commands.empty());
    // Printing and parsing again gives the same script.
    const Script again = script_ok(to_string(script));
    ASSERT_EQ(again.commands.size(), script.commands.size());
    for (std::size_t i = 0; i < script.commands.size(); ++i) {
      EXPECT_EQ(again.commands[i].at, script.commands[i].at);
      EXPECT_EQ(without_line(again.commands[i].command), without_line(script.commands[i].command));
    }
  }
  const Script partition = script_ok(kScenarioPartition);
  ASSERT_EQ(partition.commands.size(), 8u);
  EXPECT_TRUE(std::holds_alternative<NetPartition>(partition.commands[2].command));
  EXPECT_EQ(partition.commands[2].line, 4);
}

// ---- Bad input never crashes -----------------------------------------------------------------

TEST(ScriptRobustness, RandomBytes) {
  std::mt19937 random(20050701);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> length(0, 200);
  for (int i = 0; i < 3000; ++i) {
    std::string text(static_cast<std::size_t>(length(random)), '\0');
    for (char& c : text) c = static_cast<char>(byte(random));
    (void)parse_script(text, "random");
    (void)parse_command(text);
  }
}

TEST(ScriptRobustness, ShuffledTokens) {
  const std::vector<std::string> words{
      "at",           "after",   "1:30", "2s",      "blue",      "red",     "3",   "expect", "within", "and",
      "or",           "not",     "(",    ")",       "is",        "==",      "<=",  "role",   "of",     "net",
      "loss",         "0.3",     "from", "to",      "team",      "\"lbl\"", ",",   "score",  "1-0",    "goal",
      "kill",         "missing", "none", "seconds", "remaining", "measure", "for", "min",    "-5",     "penalise",
      "ball_holding", "\"",      "#"};
  std::mt19937 random(4);
  std::uniform_int_distribution<std::size_t> pick(0, words.size() - 1);
  std::uniform_int_distribution<int> count(0, 14);
  for (int i = 0; i < 5000; ++i) {
    std::string line;
    for (int n = count(random); n > 0; --n) line += words[pick(random)] + " ";
    auto result = parse_command(line);
    if (auto* command = std::get_if<Command>(&result)) {
      // Whatever parses prints back to something that parses to the same command.
      auto again = parse_command(to_string(*command));
      ASSERT_TRUE(std::holds_alternative<Command>(again)) << line << " -> " << to_string(*command);
      EXPECT_EQ(without_line(std::get<Command>(again)), without_line(*command)) << line;
    } else {
      const auto& error = std::get<ParseError>(result);
      EXPECT_GE(error.column, 1);
      EXPECT_LE(error.column, static_cast<int>(line.size()) + 1);
      EXPECT_FALSE(error.message.empty());
    }
  }
}

TEST(ScriptRobustness, LongAndDeepInput) {
  const std::string long_word(1 << 20, 'g');
  const ParseError error = parse_error(long_word);
  EXPECT_EQ(error.column, 1);
  EXPECT_LT(error.message.size(), 200u);

  std::string long_line = "goal blue";
  long_line += std::string(1 << 20, ' ');
  long_line += "red";
  EXPECT_EQ(parse_error(long_line).column, 9 + (1 << 20) + 1);

  const std::string deep = "wait until " + std::string(100000, '(') + "half is first";
  EXPECT_EQ(parse_error(deep).message, "condition nested too deeply");
  std::string nots = "wait until ";
  for (int i = 0; i < 100000; ++i) nots += "not ";
  EXPECT_EQ(parse_error(nots + "lost_ball of blue 1").message, "condition nested too deeply");

  std::string wide = "wait until half is first";
  for (int i = 0; i < 10000; ++i) wide += " and half is first";
  EXPECT_EQ(std::get<WaitUntil>(parse_ok(wide)).condition.operands.size(), 10001u);

  std::string many_lines;
  for (int i = 0; i < 20000; ++i) many_lines += "goal blue\n";
  EXPECT_EQ(script_ok(many_lines).commands.size(), 20000u);
  const std::string huge_number = "net loss 0." + std::string(100000, '1');
  EXPECT_NEAR(std::get<NetLoss>(parse_ok(huge_number)).probability, 0.111111, 1e-6);
  EXPECT_FALSE(parse_error("stall sim " + std::string(5000, '9') + "s").message.empty());
  EXPECT_EQ(to_string(parse_ok("net loss 0.0000001")), "net loss 0.0000001");
  const Command big = parse_ok("expect seconds remaining < 123456789012345678901234567890 within 1s");
  EXPECT_EQ(without_line(parse_ok(to_string(big))), without_line(big));
  expect_error("expect \"" + std::string(100, 'x'), 8, "unterminated string (a '\"' opened here is never closed)");
}

}  // namespace
}  // namespace fourlegs::game_controller::script
