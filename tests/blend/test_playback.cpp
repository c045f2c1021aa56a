// Playback state: loop / once / ping-pong, negative speed, wrap and end events, large steps.
#include "anim/blend/playback.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace glskin::anim;

TEST(Playback, LoopWrapsAndCountsWraps) {
  Playback p;
  PlaybackEvents e = advance(p, 2.0f, 1.5f);
  EXPECT_FLOAT_EQ(p.time, 1.5f);
  EXPECT_EQ(e.wraps, 0);
  e = advance(p, 2.0f, 1.0f);  // 2.5 → 0.5, one wrap
  EXPECT_FLOAT_EQ(p.time, 0.5f);
  EXPECT_EQ(e.wraps, 1);
  e = advance(p, 2.0f, 7.0f);  // 7.5 → 1.5, three wraps in one step
  EXPECT_FLOAT_EQ(p.time, 1.5f);
  EXPECT_EQ(e.wraps, 3);
}

TEST(Playback, LoopBackwardsWrapsNegatively) {
  Playback p;
  p.time = 0.5f;
  p.speed = -2.0f;                            // 1 clip second per 0.5 s
  PlaybackEvents e = advance(p, 2.0f, 0.5f);  // 0.5 - 1 = -0.5 → 1.5
  EXPECT_FLOAT_EQ(p.time, 1.5f);
  EXPECT_EQ(e.wraps, -1);
  e = advance(p, 2.0f, 0.25f);  // 1.5 - 0.5 = 1.0
  EXPECT_FLOAT_EQ(p.time, 1.0f);
  EXPECT_EQ(e.wraps, 0);
}

TEST(Playback, LoopLandingOnTheEndIsTheStart) {
  Playback p;
  p.time = 1.0f;
  const PlaybackEvents e = advance(p, 2.0f, 1.0f);
  EXPECT_EQ(p.time, 0.0f);
  EXPECT_EQ(e.wraps, 1);
}

TEST(Playback, OnceStopsAtTheEndAndFiresOnce) {
  Playback p;
  p.mode = PlayMode::Once;
  PlaybackEvents e = advance(p, 2.0f, 1.5f);
  EXPECT_FALSE(e.ended);
  e = advance(p, 2.0f, 1.5f);
  EXPECT_TRUE(e.ended);
  EXPECT_EQ(p.time, 2.0f);
  e = advance(p, 2.0f, 1.0f);  // stays at the end, no second event
  EXPECT_FALSE(e.ended);
  EXPECT_EQ(p.time, 2.0f);
}

TEST(Playback, OnceBackwardsEndsAtZero) {
  Playback p;
  p.mode = PlayMode::Once;
  p.time = 1.0f;
  p.speed = -1.0f;
  PlaybackEvents e = advance(p, 2.0f, 0.4f);
  EXPECT_FLOAT_EQ(p.time, 0.6f);
  EXPECT_FALSE(e.ended);
  e = advance(p, 2.0f, 5.0f);
  EXPECT_EQ(p.time, 0.0f);
  EXPECT_TRUE(e.ended);
}

TEST(Playback, PingPongTurnsAtBothEnds) {
  Playback p;
  p.mode = PlayMode::PingPong;
  PlaybackEvents e = advance(p, 2.0f, 2.5f);  // 0 → 2, bounce, back to 1.5
  EXPECT_FLOAT_EQ(p.time, 1.5f);
  EXPECT_EQ(p.direction, -1);
  EXPECT_EQ(e.bounces, 1);
  e = advance(p, 2.0f, 1.0f);  // 1.5 → 0.5, still backwards
  EXPECT_FLOAT_EQ(p.time, 0.5f);
  EXPECT_EQ(e.bounces, 0);
  e = advance(p, 2.0f, 1.0f);  // 0.5 → 0, bounce, → 0.5 forwards
  EXPECT_FLOAT_EQ(p.time, 0.5f);
  EXPECT_EQ(p.direction, 1);
  EXPECT_EQ(e.bounces, 1);
  e = advance(p, 2.0f, 8.0f);  // 0.5 + 8 along the unfolded line: 8.5 = 4 periods of 2 crossed
  EXPECT_EQ(e.bounces, 4);
  EXPECT_FLOAT_EQ(p.time, 0.5f);
  EXPECT_EQ(p.direction, 1);
}

TEST(Playback, PingPongWithNegativeSpeedRunsTheLegsInReverse) {
  Playback p;
  p.mode = PlayMode::PingPong;
  p.time = 0.5f;
  p.speed = -1.0f;
  const PlaybackEvents e = advance(p, 2.0f, 1.0f);  // 0.5 → 0, bounce, → 0.5 on the back leg's reverse
  EXPECT_FLOAT_EQ(p.time, 0.5f);
  EXPECT_EQ(e.bounces, 1);
  EXPECT_EQ(p.direction, -1);  // the back leg, played with negative speed, moves forwards in clip time
  advance(p, 2.0f, 0.25f);
  EXPECT_FLOAT_EQ(p.time, 0.75f);
}

TEST(Playback, EmptyClipAndBadStepsAreHarmless) {
  Playback p;
  p.time = 0.3f;
  advance(p, 0.0f, 1.0f);
  EXPECT_EQ(p.time, 0.0f);
  p.time = 0.3f;
  advance(p, 2.0f, NAN);
  EXPECT_EQ(p.time, 0.3f);
  p.speed = INFINITY;
  advance(p, 2.0f, 1.0f);
  EXPECT_EQ(p.time, 0.3f);
}

TEST(Playback, NormalizedTimeAndWrapTime) {
  Playback p;
  p.time = 0.5f;
  EXPECT_FLOAT_EQ(normalized_time(p, 2.0f), 0.25f);
  EXPECT_EQ(normalized_time(p, 0.0f), 0.0f);
  EXPECT_FLOAT_EQ(wrap_time(5.5f, 2.0f), 1.5f);
  EXPECT_FLOAT_EQ(wrap_time(-0.5f, 2.0f), 1.5f);
  EXPECT_EQ(wrap_time(4.0f, 2.0f), 0.0f);
  EXPECT_EQ(wrap_time(NAN, 2.0f), 0.0f);
}

}  // namespace
