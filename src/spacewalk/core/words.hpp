#pragma once
/// \file words.hpp
/// Tables between enumerated settings and the words a user types for them (a command-line
/// value, a script argument, a Python keyword value, a view-state JSON string). Each layer
/// keeps its own tables (walk/words.hpp: walking; render/words.hpp: drawing); every front
/// end reads and writes the words through them, so a saved state, a script and a flag agree.
#include <spacewalk/core/error.hpp>

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sw {

/// The M words of an enumeration E, in the order they are listed to a user.
template <class E, size_t M>
using NameTable = std::array<std::pair<E, std::string_view>, M>;

/// The word of a value (the table's first entry for a value it lacks).
/// \param t  the setting's table
/// \param v  the value
/// \return the word of v in t
template <class E, size_t M>
std::string_view name_of(const NameTable<E, M>& t, E v) {
  for (const auto& [e, n] : t)
    if (e == v) return n;
  return t[0].second;
}

/// The value of a word; none for a word the table lacks.
/// \param t     the setting's table
/// \param word  the word, matched exactly (case counts)
/// \return the value of `word`, or std::nullopt
template <class E, size_t M>
std::optional<E> value_of(const NameTable<E, M>& t, std::string_view word) {
  for (const auto& [e, n] : t)
    if (n == word) return e;
  return std::nullopt;
}

/// The words of a table as a user reads them: "facet, smooth or frames".
/// \param t  the setting's table
/// \return its words joined by ", " and a last " or " (for messages)
template <class E, size_t M>
std::string word_list(const NameTable<E, M>& t) {
  std::string s;
  for (size_t i = 0; i < M; ++i) {
    if (i > 0) s += i + 1 == M ? " or " : ", ";
    s += t[i].second;
  }
  return s;
}

/// The words of a table, in order (a command line's list of accepted values).
/// \param t  the setting's table
/// \return its words, in the table's order
template <class E, size_t M>
std::vector<std::string> words(const NameTable<E, M>& t) {
  std::vector<std::string> w;
  for (const auto& [e, n] : t) w.emplace_back(n);
  return w;
}

/// The value of a word of setting `what`.
/// \param t     the setting's table
/// \param word  the word given
/// \param what  the setting's name in the message
/// \return the value
/// \throw ArgumentError "WHAT: 'WORD' is not a, b or c" for a word the table lacks
template <class E, size_t M>
E parse_word(const NameTable<E, M>& t, std::string_view word, std::string_view what) {
  if (auto e = value_of(t, word)) return *e;
  throw ArgumentError(std::string(what) + ": '" + std::string(word) + "' is not " + word_list(t));
}

}  // namespace sw
