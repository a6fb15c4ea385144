// The X3D TimeSensor clock (anim/clip.h), against the rules of 19775-1 §8.4.1 worked by hand.
#include "anim/clip.h"

#include <doctest/doctest.h>

using namespace hanim;
using namespace hanim::anim;

TEST_SUITE("anim") {
  TEST_CASE("A looping TimeSensor's fraction is the fractional part of elapsed / cycleInterval") {
    ClipTiming t;
    t.cycleInterval = 2;
    t.loop = true;
    CHECK(timeSensorAfter(t, 0).started);
    CHECK(timeSensorAfter(t, 0).fraction == 0);
    CHECK(timeSensorAfter(t, 0.5).fraction == doctest::Approx(0.25));
    CHECK(timeSensorAfter(t, 2.5).fraction == doctest::Approx(0.25));
    CHECK(timeSensorAfter(t, 7).fraction == doctest::Approx(0.5));
    CHECK(timeSensorAfter(t, 7).active);
  }

  TEST_CASE("At an exact multiple of cycleInterval after the start the fraction is 1, not 0") {
    ClipTiming t;
    t.cycleInterval = 2;
    t.loop = true;
    CHECK(timeSensorAfter(t, 2).fraction == 1);
    CHECK(timeSensorAfter(t, 4).fraction == 1);
    CHECK(timeSensorAfter(t, 4).active);
  }

  TEST_CASE("Without loop the sensor stops at the end of one cycle and the fraction stays 1") {
    ClipTiming t;
    t.cycleInterval = 3.73;
    t.startTime = 1000.1;  // start + cycle − start is not exactly cycle in doubles
    TimeSensorState mid = timeSensorAt(t, 1000.1 + 1.865);
    CHECK(mid.active);
    CHECK(mid.fraction == doctest::Approx(0.5));
    TimeSensorState end = timeSensorAt(t, 1000.1 + 3.73);
    CHECK_FALSE(end.active);
    CHECK(end.fraction == 1);
    CHECK(timeSensorAt(t, 5000).fraction == 1);
    CHECK(timeSensorAt(t, 5000).started);
  }

  TEST_CASE("Before startTime, or when disabled, the sensor has sent nothing") {
    ClipTiming t;
    t.startTime = 10;
    CHECK_FALSE(timeSensorAt(t, 9.99).started);
    CHECK_FALSE(timeSensorAfter(t, -0.01).started);
    t.enabled = false;
    CHECK_FALSE(timeSensorAt(t, 10.5).started);
  }

  TEST_CASE("stopTime after startTime stops the sensor with the fraction it had then") {
    ClipTiming t;
    t.cycleInterval = 4;
    t.loop = true;
    t.startTime = 10;
    t.stopTime = 11;
    CHECK(timeSensorAt(t, 10.5).fraction == doctest::Approx(0.125));
    TimeSensorState s = timeSensorAt(t, 12);
    CHECK_FALSE(s.active);
    CHECK(s.fraction == doctest::Approx(0.25));
  }

  TEST_CASE("stopTime at or before startTime is ignored") {
    ClipTiming t;
    t.cycleInterval = 4;
    t.startTime = 10;
    t.stopTime = 5;
    TimeSensorState s = timeSensorAt(t, 12);
    CHECK(s.active);
    CHECK(s.fraction == doctest::Approx(0.5));
  }

  TEST_CASE("A cycleInterval of zero gives fraction 1 once started") {
    ClipTiming t;
    t.cycleInterval = 0;
    CHECK(timeSensorAfter(t, 0.3).fraction == 1);
  }

  // timeSensorAfter: the clock once a browser has started the clip (a TouchSensor sets
  // startTime to now, later than every SFTime of the file).

  TEST_CASE("After a start, a stopTime at or before the new startTime is ignored: it loops on") {
    ClipTiming t;  // nancy_h-anim.wrl's Run_Time
    t.cycleInterval = 1;
    t.loop = true;
    t.startTime = -1;
    t.stopTime = 0;
    TimeSensorState s = timeSensorAfter(t, 1.3);  // 1.3 / 1 = 1.3: fraction 0.3
    CHECK(s.started);
    CHECK(s.active);
    CHECK(s.fraction == doctest::Approx(0.3));
    CHECK(timeSensorAfter(t, 0.3).fraction == doctest::Approx(0.3));
    CHECK(timeSensorAfter(t, 1e4 + 0.25).fraction == doctest::Approx(0.25));
    // Walk_Time: cycleInterval 2, so 1 s is half way.
    t.cycleInterval = 2;
    CHECK(timeSensorAfter(t, 1).fraction == doctest::Approx(0.5));
    CHECK(timeSensorAfter(t, 2.6).fraction == doctest::Approx(0.3));
    // The same as the absolute rule with startTime set to a later now (S = 1.8e9 s, 2027).
    ClipTiming browser = t;
    browser.startTime = 1.8e9;
    CHECK(timeSensorAt(browser, 1.8e9 + 2.6).fraction == doctest::Approx(0.3).epsilon(1e-6));
    CHECK(timeSensorAt(browser, 1.8e9 + 2.6).active);
  }

  TEST_CASE("After a start, a stopTime after the file's startTime does not stop the clip") {
    ClipTiming t;  // in 1970 both were past before any browser ran
    t.cycleInterval = 4;
    t.loop = true;
    t.startTime = 0;
    t.stopTime = 5;
    CHECK(timeSensorAfter(t, 6).active);
    CHECK(timeSensorAfter(t, 6).fraction == doctest::Approx(0.5));  // 6 / 4 = 1.5
    // The absolute rule, read from the file as it stands, stops at 5 with 5 / 4 = 1.25.
    CHECK_FALSE(timeSensorAt(t, 6).active);
    CHECK(timeSensorAt(t, 6).fraction == doctest::Approx(0.25));
  }

  TEST_CASE("After a start, loop FALSE ends at fraction 1 after one cycle and holds it") {
    ClipTiming t;  // nancy_h-anim.wrl's Jump_Time
    t.cycleInterval = 2;
    t.startTime = -1;
    t.stopTime = 0;
    CHECK(timeSensorAfter(t, 0.5).fraction == doctest::Approx(0.25));
    CHECK(timeSensorAfter(t, 1.999).active);
    TimeSensorState end = timeSensorAfter(t, 2);
    CHECK_FALSE(end.active);
    CHECK(end.fraction == 1);
    CHECK(timeSensorAfter(t, 7.3).fraction == 1);
    CHECK(timeSensorAfter(t, 7.3).started);
  }

  TEST_CASE("After a start, cycle boundaries: 0 at the start, 1 at each end, then on again") {
    ClipTiming t;
    t.cycleInterval = 0.5;
    t.loop = true;
    t.startTime = -1;
    t.stopTime = 0;
    CHECK(timeSensorAfter(t, 0).started);
    CHECK(timeSensorAfter(t, 0).fraction == 0);
    CHECK(timeSensorAfter(t, 0.5).fraction == 1);
    CHECK(timeSensorAfter(t, 1.5).fraction == 1);
    CHECK(timeSensorAfter(t, 0.625).fraction == doctest::Approx(0.25));  // 1.25 cycles
    CHECK_FALSE(timeSensorAfter(t, -0.01).started);                      // before the start
  }

  TEST_CASE("After a start, enabled FALSE sends nothing, whatever the times") {
    ClipTiming t;
    t.loop = true;
    t.startTime = -1;
    t.stopTime = 0;
    t.enabled = false;
    CHECK_FALSE(timeSensorAfter(t, 0.3).started);
    CHECK_FALSE(timeSensorAfter(t, 0.3).active);
    CHECK(timeSensorAfter(t, 0.3).fraction == 0);
  }

  TEST_CASE("jointsDriven lists each joint once, sorted, and findClip finds by name") {
    Clip c;
    c.name = "walk";
    Track a, b, d, e;
    a.index = 5;
    b.index = 2;
    d.index = 5;
    d.field = ChannelField::Translation;
    e.target = ChannelTarget::Site;
    e.index = 1;
    c.tracks = {a, b, d, e};
    CHECK(c.jointsDriven() == std::vector<int>{2, 5});
    std::vector<Clip> clips{Clip{}, c};
    CHECK(findClip(clips, "walk") == 1);
    CHECK(findClip(clips, "run") == -1);
  }

}  // TEST_SUITE
