// PDDL parsing: the supported fragment, and a precise message for everything else.
#include <gtest/gtest.h>

#include "planning_support.h"

namespace grab_tamp::test {
namespace {

const char* kTinyDomain = R"(
(define (domain tiny)
  (:requirements :strips :typing)
  (:types room - place  place)
  (:predicates (at ?p - place) (visited ?r - room))
  (:action go :parameters (?from ?to - room)
    :precondition (at ?from)
    :effect (and (at ?to) (visited ?to) (not (at ?from)))))
)";

std::string domainError(const std::string& text) {
  return inputErrorOf([&] { parseDomain(text, "d.pddl"); });
}

std::string problemError(const std::string& text) {
  const Domain domain = parseDomain(kTinyDomain, "tiny.pddl");
  return inputErrorOf([&] { parseProblem(text, "p.pddl", domain); });
}

std::string tinyWith(const std::string& from, const std::string& to) {
  std::string text = kTinyDomain;
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST(Pddl, ParsesTypesPredicatesAndActionsOfGripper) {
  const Domain domain = loadDomain(pddlPath("gripper-domain"));
  EXPECT_EQ(domain.name, "gripper");
  EXPECT_EQ(domain.predicates.size(), 4U);
  ASSERT_EQ(domain.actions.size(), 3U);
  const ActionSchema& pick = *domain.findAction("pick");
  EXPECT_EQ(pick.parameters[2].name, "?g");
  EXPECT_EQ(pick.parameters[2].type, "gripper");
  EXPECT_EQ(pick.precondition.size(), 3U);
  EXPECT_EQ(pick.add.size(), 1U);
  EXPECT_EQ(pick.del.size(), 2U);
  const Problem problem = loadProblem(pddlPath("gripper-4"), domain);
  EXPECT_EQ(problem.objects.size(), 8U);
  EXPECT_EQ(problem.init.size(), 7U);
  EXPECT_EQ(problem.goal.size(), 4U);
}

TEST(Pddl, TypeHierarchyIsTransitive) {
  const Domain domain = loadDomain(pddlPath("logistics-domain"));
  EXPECT_TRUE(domain.isSubtype("truck", "physobj"));
  EXPECT_TRUE(domain.isSubtype("airport", "location"));
  EXPECT_TRUE(domain.isSubtype("truck", "object"));
  EXPECT_FALSE(domain.isSubtype("location", "airport"));
}

TEST(Pddl, NamesAreCaseInsensitiveAndCommentsIgnored) {
  const Domain domain = parseDomain(R"(
    ; a comment
    (DEFINE (DOMAIN Tiny) (:REQUIREMENTS :STRIPS)  ; another
      (:PREDICATES (On ?X))
      (:ACTION Flip :PARAMETERS (?X) :PRECONDITION (ON ?x) :EFFECT (NOT (on ?X)))))",
                                    "upper.pddl");
  EXPECT_EQ(domain.name, "tiny");
  ASSERT_NE(domain.findAction("flip"), nullptr);
  EXPECT_EQ(domain.findAction("flip")->del[0].args[0], "?x");
}

// Two things IPC domains contain and Fast Downward accepts.
TEST(Pddl, AVariableMayFollowANameDirectlyAndADeclarationMayRepeatAVariable) {
  const Domain domain =
      parseDomain(tinyWith("(:predicates (at ?p - place) (visited ?r - room))",
                           "(:predicates (at?p - place) (visited ?r - room) (linked ?r ?r - room))"),
                  "d.pddl");
  ASSERT_NE(domain.findPredicate("at"), nullptr);
  EXPECT_EQ(domain.findPredicate("at")->parameters.size(), 1U);
  ASSERT_NE(domain.findPredicate("linked"), nullptr);
  EXPECT_EQ(domain.findPredicate("linked")->parameters.size(), 2U);
  EXPECT_EQ(domain.findPredicate("linked")->parameters[1].type, "room");
  const Domain joined = parseDomain(tinyWith(":precondition (at ?from)", ":precondition (at?from)"), "d.pddl");
  EXPECT_EQ(joined.findAction("go")->precondition[0].args, std::vector<std::string>{"?from"});
}

TEST(Pddl, NegativePreconditionsAndEqualityNeedTheirRequirements) {
  const Domain domain = loadDomain(pddlPath("blocksworld-domain"));
  const ActionSchema& stack = *domain.findAction("stack");
  EXPECT_TRUE(stack.precondition.back().isEquality());
  EXPECT_TRUE(stack.precondition.back().negated);
  EXPECT_NE(domainError(tinyWith(":precondition (at ?from)", ":precondition (not (at ?from))"))
                .find("d.pddl:7:19: negative condition (not (at ?from)) needs requirement :negative-preconditions"),
            std::string::npos);
  EXPECT_NE(domainError(tinyWith(":precondition (at ?from)", ":precondition (= ?from ?to)"))
                .find("equality needs requirement :equality"),
            std::string::npos);
}

TEST(Pddl, UnsupportedFeaturesAreRefusedByName) {
  EXPECT_NE(domainError(tinyWith(":strips :typing", ":strips :typing :conditional-effects"))
                .find("d.pddl:3:34: requirement :conditional-effects is not supported"),
            std::string::npos);
  EXPECT_NE(domainError(tinyWith("(visited ?to)", "(when (at ?to) (visited ?to))"))
                .find("(when ...) needs requirement :conditional-effects, which is not supported"),
            std::string::npos);
  EXPECT_NE(domainError(tinyWith(":precondition (at ?from)", ":precondition (or (at ?from) (at ?to))"))
                .find("(or ...) needs requirement :disjunctive-preconditions"),
            std::string::npos);
  EXPECT_NE(domainError(tinyWith(":precondition (at ?from)", ":precondition (forall (?r - room) (at ?r))"))
                .find("(forall ...) needs requirement :universal-preconditions"),
            std::string::npos);
  EXPECT_NE(domainError(tinyWith("(:types room - place  place)", "(:types room - (either place thing) place)"))
                .find("(either ...) types are not supported"),
            std::string::npos);
  EXPECT_NE(domainError(tinyWith(":strips :typing", ":strips :typing :fancy")).find("unknown requirement ':fancy'"),
            std::string::npos);
}

TEST(Pddl, UndefinedNamesArityAndUnboundVariablesAreReportedWithTheirPosition) {
  const std::string errors = domainError(tinyWith("(visited ?to)", "(visitd ?to) (at ?to ?from) (at ?nowhere)"));
  EXPECT_NE(errors.find("d.pddl:8:27: undefined predicate 'visitd' in action go"), std::string::npos) << errors;
  EXPECT_NE(errors.find("d.pddl:8:40: predicate 'at' takes 1 arguments, (at ?to ?from) has 2 in action go"),
            std::string::npos)
      << errors;
  EXPECT_NE(errors.find("d.pddl:8:55: unbound variable ?nowhere in (at ?nowhere) in action go"), std::string::npos)
      << errors;
  EXPECT_NE(domainError(tinyWith("(visited ?r - room)", "(visited ?r - rooom)")).find("undefined type 'rooom' of '?r'"),
            std::string::npos);
}

TEST(Pddl, DuplicatesAreReported) {
  EXPECT_NE(domainError(tinyWith("(visited ?r - room)", "(visited ?r - room) (at ?q - place)"))
                .find("duplicate predicate 'at'"),
            std::string::npos);
  EXPECT_NE(domainError(tinyWith("(?from ?to - room)", "(?from ?from - room)")).find("duplicate parameter '?from'"),
            std::string::npos);
  EXPECT_NE(problemError("(define (problem p) (:domain tiny) (:objects a b a - room) (:init) (:goal (at a)))")
                .find("duplicate object 'a'"),
            std::string::npos);
}

TEST(Pddl, ProblemErrorsNameTheFileAndTheAtom) {
  const std::string errors = problemError(R"((define (problem p) (:domain tiny)
    (:objects kitchen hall - room)
    (:init (at kitchen) (at garden) (visited kitchen hall))
    (:goal (and (at hall) (at ?somewhere)))))");
  EXPECT_NE(errors.find("p.pddl:3:25: undefined object garden in the initial state: (at garden)"), std::string::npos)
      << errors;
  EXPECT_NE(errors.find("p.pddl:3:37: predicate 'visited' takes 1 arguments"), std::string::npos) << errors;
  EXPECT_NE(errors.find("p.pddl:4:27: variable ?somewhere in the goal: (at ?somewhere)"), std::string::npos) << errors;
  EXPECT_NE(problemError("(define (problem p) (:domain tiny) (:objects a - room) (:init) (:goal (not (at a))))")
                .find("negative condition (not (at a)) needs requirement :negative-preconditions"),
            std::string::npos);
  EXPECT_NE(problemError("(define (problem p) (:domain other) (:objects a - room) (:init) (:goal (at a)))")
                .find("the problem is for domain 'other', not 'tiny'"),
            std::string::npos);
  EXPECT_NE(problemError("(define (problem p) (:domain tiny) (:objects a - room) (:init))").find("has no (:goal ...)"),
            std::string::npos);
  EXPECT_NE(problemError("(define (problem p) (:domain tiny) (:objects a - room) (:init) (:goal (at a)) (:metric minimize (total-cost)))")
                .find("needs requirement :action-costs, which is not supported"),
            std::string::npos);
}

TEST(Pddl, TypeMismatchesInTheInitialStateAreErrors) {
  const std::string errors = problemError(
      "(define (problem p) (:domain tiny) (:objects porch - place hall - room) (:init (visited porch)) (:goal (at hall)))");
  EXPECT_NE(errors.find("porch has type place but argument 1 of 'visited' has type room"), std::string::npos) << errors;
}

TEST(Pddl, UnbalancedParenthesesAreReported) {
  EXPECT_NE(domainError("(define (domain d)\n  (:predicates (p)").find("d.pddl:2:3: '(' is never closed"), std::string::npos);
  EXPECT_NE(domainError("(define (domain d)))").find("d.pddl:1:20: unexpected ')'"), std::string::npos);
  EXPECT_NE(domainError("(domain d)").find("expected exactly one (define (domain NAME) ...)"), std::string::npos);
  // Nesting a hostile file deep enough to overflow a recursive reader's stack is refused before that.
  EXPECT_NE(domainError(std::string(100000, '(')).find("d.pddl:1:1001: lists nested more than 1000 deep"), std::string::npos);
}

TEST(Pddl, ANameWithoutAQuestionMarkAmongParametersIsNoVariable) {
  const std::string errors = domainError(tinyWith(":parameters (?from ?to - room)", ":parameters (?from storage - room)"));
  EXPECT_NE(errors.find("'storage' in the parameters of action 'go' is no variable: a parameter starts with '?'"),
            std::string::npos) << errors;
}

TEST(Pddl, AControlCharacterIsNamedWhereItIs) {
  const std::string errors = domainError(std::string("(define (domain d)\n  (:predicates (p") + '\0' + "q)))");
  EXPECT_NE(errors.find("d.pddl:2:18: control character 0x00 in a name: not PDDL text"), std::string::npos) << errors;
}

TEST(Pddl, MissingFileIsNamed) {
  EXPECT_NE(inputErrorOf([] { loadDomain("/nonexistent/d.pddl"); }).find("/nonexistent/d.pddl: cannot open file"),
            std::string::npos);
}

}  // namespace
}  // namespace grab_tamp::test
