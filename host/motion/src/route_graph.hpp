#pragma once
// The shortest way round discs held where they are (and round the defense areas a route
// must keep out of, inside the field): A* over a visibility graph whose nodes are the
// corners of an octagon just outside each disc the way may go round, every disc blocking.
// For the ways one via point cannot find: round a disc the robot stands beside (a U-turn),
// or through a crowd. The caller gives the discs to go round and adds the ones that turn
// out to be in the way (`blockers`) for the next try.
#include <Eigen/Core>
#include <span>
#include <vector>

namespace rd::motion {

struct GraphScene {
    struct Disc {
        Eigen::Vector2d centre;
        double radius;
    };
    struct Box {  // open: its edges may be touched
        Eigen::Vector2d min, max;
    };
    std::vector<Disc> discs;
    std::vector<Box> areas;
    Box field;                             // the centre must stay in it
    std::vector<Eigen::Vector2d> corners;  // extra nodes (round the areas)
};

// Fills `vias` (the points between from and to) and returns true when a way is found;
// `blockers` gets the discs (indices) that blocked an edge the search tried and that are not
// in `round`.
bool shortest_way(const GraphScene& scene, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                  std::span<const int> round, std::vector<Eigen::Vector2d>& vias, std::vector<int>& blockers);

}  // namespace rd::motion
