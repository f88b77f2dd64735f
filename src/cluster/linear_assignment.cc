// Shortest augmenting paths with row and column potentials (Hungarian method in the Jonker-Volgenant
// form), O(rows^2 * cols). Written by hand: dlib's max_cost_assignment takes integer costs only.

#include "aerial_lift/cluster/linear_assignment.h"

#include <limits>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

// rows <= cols; returns each row's column. Index 0 of u, v, match and way is a sentinel.
std::vector<int> assignRows(const Eigen::MatrixXd& cost) {
  const int rows = static_cast<int>(cost.rows());
  const int cols = static_cast<int>(cost.cols());
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> u(rows + 1, 0.0), v(cols + 1, 0.0);
  std::vector<int> match(cols + 1, 0);  // column -> row (1-based), 0 = free
  std::vector<int> way(cols + 1, 0);    // previous column on the shortest path
  std::vector<double> slack(cols + 1);
  std::vector<char> visited(cols + 1);
  for (int row = 1; row <= rows; ++row) {
    match[0] = row;
    int column = 0;
    std::fill(slack.begin(), slack.end(), infinity);
    std::fill(visited.begin(), visited.end(), 0);
    do {  // grow the shortest-path tree until it reaches a free column
      visited[column] = 1;
      const int current_row = match[column];
      double delta = infinity;
      int next = 0;
      for (int j = 1; j <= cols; ++j) {
        if (visited[j]) continue;
        const double reduced = cost(current_row - 1, j - 1) - u[current_row] - v[j];
        if (reduced < slack[j]) {
          slack[j] = reduced;
          way[j] = column;
        }
        if (slack[j] < delta) {
          delta = slack[j];
          next = j;
        }
      }
      for (int j = 0; j <= cols; ++j) {
        if (visited[j]) {
          u[match[j]] += delta;
          v[j] -= delta;
        } else {
          slack[j] -= delta;
        }
      }
      column = next;
    } while (match[column] != 0);
    do {  // augment along the path
      const int previous = way[column];
      match[column] = match[previous];
      column = previous;
    } while (column != 0);
  }
  std::vector<int> result(rows, -1);
  for (int j = 1; j <= cols; ++j) {
    if (match[j] != 0) result[match[j] - 1] = j - 1;
  }
  return result;
}

}  // namespace

std::vector<int> solveLinearAssignment(const Eigen::MatrixXd& cost) {
  if (!cost.allFinite()) throw Error("linear assignment: costs contain NaN or infinite values");
  if (cost.rows() == 0 || cost.cols() == 0) return std::vector<int>(cost.rows(), -1);
  if (cost.rows() <= cost.cols()) return assignRows(cost);
  const std::vector<int> row_of_column = assignRows(cost.transpose());
  std::vector<int> result(cost.rows(), -1);
  for (size_t column = 0; column < row_of_column.size(); ++column) {
    result[row_of_column[column]] = static_cast<int>(column);
  }
  return result;
}

}  // namespace aerial_lift
