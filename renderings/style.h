// How a frame looks: every colour and size the renderer uses, named in one place.
// World sizes are in metres; pixel sizes are "reference pixels" of a 960-pixel-tall image and
// scale with the image height.
#pragma once

#include "renderings/image.h"

namespace susano::render::style {

// --- colours ------------------------------------------------------------------------------
inline constexpr Color kBackground{24, 26, 29};  // outside the field walls
inline constexpr Color kCarpet{34, 122, 54};     // the green carpet inside the walls
inline constexpr Color kFieldWall{92, 96, 102};  // the wall around the carpet
inline constexpr Color kLine{255, 255, 255};     // field markings
inline constexpr Color kGoalWall{28, 28, 30};    // goal side and back walls
inline constexpr Color kGoalInside{24, 98, 44};  // the carpet inside a goal, a little darker

inline constexpr Color kBlue{32, 96, 235};          // blue robots
inline constexpr Color kYellow{245, 205, 20};       // yellow robots
inline constexpr Color kBlueLight{125, 170, 255};   // blue text and annotations
inline constexpr Color kYellowLight{255, 226, 96};  // yellow text and annotations
inline constexpr Color kBlueId{255, 255, 255};      // id number on a blue robot
inline constexpr Color kYellowId{0, 0, 0};          // id number on a yellow robot
inline constexpr Color kRobotOutline{12, 12, 14};
// The bar on the flat front: a dark shade of the team colour, so that it never reads as a digit
// next to a yellow robot's black id.
inline constexpr Color kBlueDribbler{10, 32, 100};
inline constexpr Color kYellowDribbler{150, 108, 0};
inline constexpr Color kDribblerContact{255, 140, 30};  // the bar while it touches the ball

inline constexpr Color kBall{255, 128, 0};
inline constexpr Color kBallOutline{110, 45, 0};
inline constexpr Color kBallShadow{0, 0, 0, 100};
inline constexpr Color kTrail{255, 168, 60};
inline constexpr double kTrailMaxAlpha = 0.85;  // the newest end of the trail

inline constexpr Color kHeader{16, 18, 21};
inline constexpr Color kHeaderText{236, 238, 240};
inline constexpr Color kHeaderDimText{150, 156, 164};
inline constexpr Color kCommandHalt{240, 70, 70};
inline constexpr Color kCommandStop{255, 160, 50};
inline constexpr Color kCommandRunning{100, 220, 120};
inline constexpr Color kTextShadow{0, 0, 0, 190};  // behind text on the carpet
inline constexpr Color kPlacement{255, 255, 255};  // ball placement target without a team
inline constexpr double kAnnotationAlpha = 0.9;
inline constexpr double kTargetLineAlpha = 0.55;

// --- world sizes [m] ---------------------------------------------------------------------
inline constexpr double kFieldWallThickness = 0.06;  // drawn outside the carpet
inline constexpr double kCenterToDribbler = 0.075;   // the flat front's distance from the centre
inline constexpr double kDribblerWidth = 0.014;      // thickness of the front bar
inline constexpr double kMarkRadius = 0.025;         // penalty marks and centre mark
inline constexpr double kTargetCrossSize = 0.07;     // half the span of a target cross
inline constexpr double kInterceptRadius = 0.09;
inline constexpr double kPlacementRadius = 0.15;  // the rules' placement tolerance
inline constexpr double kTrailBreakDistance =
    0.5;  // a longer jump between ticks starts a new trail
inline constexpr double kShadowOffsetPerHeight = 0.8;  // [m/m] light from the upper left
inline constexpr double kBallGrowthPerHeight = 0.6;    // [1/m] a chipped ball looks bigger
inline constexpr double kTrailDuration = 1.0;          // [s]

// --- reference pixel sizes (960-pixel-tall image) ------------------------------------------
inline constexpr float kReferenceHeight = 960.0f;
inline constexpr float kMinLineWidth = 2.0f;   // field lines never thinner (they are 10 mm)
inline constexpr float kMinBallRadius = 4.5f;  // the ball never smaller (it is 21.5 mm)
inline constexpr float kRobotOutlineWidth = 1.3f;
inline constexpr float kBallOutlineWidth = 1.0f;
inline constexpr float kMinDribblerWidth = 2.2f;
inline constexpr float kAnnotationLineWidth = 1.6f;
inline constexpr float kPassLineWidth = 2.6f;
inline constexpr float kDash = 6.0f;
inline constexpr float kDashGap = 4.0f;
inline constexpr float kArrowLength = 12.0f;
inline constexpr float kArrowWidth = 10.0f;
inline constexpr float kMinMarkerSize = 4.0f;  // target crosses and rings
inline constexpr float kTextShadowOffset = 1.0f;
inline constexpr float kMinFloor = 1.0f;  // no stroke thinner than one output pixel

// --- layout --------------------------------------------------------------------------------
inline constexpr float kHeaderHeightFraction = 0.075f;  // of the image height
inline constexpr float kMarginFraction = 0.012f;        // around the field, of the image height
inline constexpr float kHeaderLargeText = 0.34f;        // of the header height
inline constexpr float kHeaderSmallText = 0.23f;
inline constexpr float kHeaderRow1 = 0.42f;  // baselines, of the header height
inline constexpr float kHeaderRow2 = 0.82f;
inline constexpr float kHeaderPadding = 0.012f;    // left and right, of the image width
inline constexpr float kRobotIdText = 1.2f;        // of the robot radius [px]
inline constexpr float kRobotIdMaxWidth = 1.45f;   // of the robot radius: widest id
inline constexpr float kAnnotationText = 11.0f;    // [reference px]
inline constexpr float kMinAnnotationText = 8.0f;  // [px] below this it is not drawn
inline constexpr float kLabelGap = 3.0f;           // [reference px] robot edge to its label
inline constexpr float kScoreGap = 0.6f;           // team name to score, of the text size

}  // namespace susano::render::style
