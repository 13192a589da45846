#include "HeaderCheck.h"

#include "opal/io/FileChecks.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

namespace opal::importer {

namespace {

std::string readPrefix(const std::filesystem::path& file, std::size_t bytes) {
    std::ifstream in(file, std::ios::binary);
    std::string prefix(bytes, '\0');
    in.read(prefix.data(), static_cast<std::streamsize>(bytes));
    prefix.resize(static_cast<std::size_t>(in.gcount()));
    return prefix;
}

std::string count(std::uintmax_t n) { return std::to_string(n); }

// A word that is wholly one finite number ("-12.5", "+3", "1e-3"), read without the locale.
// The readers behind the check take what a number's first characters give and drop the rest,
// so "2nan910194" became 2 and "nan388070" a coordinate left unset: a damaged file whose
// vertices landed anywhere.
bool isFiniteNumber(const std::string& word) {
    const char* first = word.data();
    const char* last = word.data() + word.size();
    if (first != last && *first == '+') ++first;
    if (first == last || *first == '+') return false;
    double value = 0.0;
    const auto [end, error] = std::from_chars(first, last, value);
    return error == std::errc() && end == last && std::isfinite(value);
}

// The message for a word that should have been a finite number.
std::string notAFiniteNumber(const std::string& word) { return "holds \"" + word.substr(0, 24) + "\", not a finite number"; }

bool looksLikeText(const std::string& bytes) {
    for (const unsigned char c : bytes)
        if (c == 0 || (c < 32 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != '\v')) return false;
    return true;
}

// The numbers of an ASCII STL: "facet normal nx ny nz" and "vertex x y z", each three finite
// numbers (the reader keeps what a damaged number's first characters give).
Status checkStlAsciiNumbers(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::string line, word;
    std::uintmax_t line_number = 0;
    while (std::getline(in, line)) {
        ++line_number;
        std::istringstream words(line);
        if (!(words >> word)) continue;
        std::string what;
        if (word == "vertex") what = "vertex";
        else if (word == "facet" && (words >> word) && word == "normal") what = "facet normal";
        else continue;
        std::size_t n = 0;
        while (words >> word) {
            if (!isFiniteNumber(word)) return makeError("line " + count(line_number) + ": the " + what + " " + notAFiniteNumber(word));
            ++n;
        }
        if (n != 3)
            return makeError("line " + count(line_number) + ": \"" + what + "\" needs 3 numbers, this one has " + std::to_string(n));
    }
    return Status::success();
}

Result<FileFormat> checkStl(const std::filesystem::path& file, std::uintmax_t size) {
    const std::string head = readPrefix(file, 512);
    std::uint32_t triangles = 0;
    if (head.size() >= 84) std::memcpy(&triangles, head.data() + 80, 4);
    const std::uintmax_t binary_size = 84 + 50ull * triangles;
    // A binary STL may begin with "solid" too; the size decides, as in OpenMesh's reader.
    if (head.size() >= 84 && binary_size == size) {
        if (triangles == 0) return makeError("the binary STL holds no triangles");
        return FileFormat{"STL (binary)", "stl"};
    }
    const auto first = head.find_first_not_of(" \t\r\n");
    const bool ascii = first != std::string::npos && head.compare(first, 5, "solid") == 0 && looksLikeText(head);
    if (ascii) {
        if (const Status numbers = checkStlAsciiNumbers(file); !numbers) return makeError(numbers.error());
        return FileFormat{"STL (ascii)", "stl"};
    }
    if (size < 84) return makeError("too short for an STL file (" + count(size) + " bytes; a binary STL has at least 84)");
    if (binary_size > size)
        return makeError("not a complete STL file: as binary STL its header announces " + count(triangles) +
                         " triangles (" + count(binary_size) + " bytes), but the file has " + count(size) +
                         " bytes (truncated, or not an STL file)");
    return makeError("not an STL file: it does not start with \"solid\" and its size (" + count(size) +
                     " bytes) does not match the " + count(triangles) + " triangles its binary header announces");
}

struct PlyProperty {
    std::string name;
    std::uintmax_t size = 0;        // the scalar's, or the list items'
    std::uintmax_t count_size = 0;  // a list's count field; 0 for a scalar
};

struct PlyElement {
    std::string name;
    std::vector<PlyProperty> layout;
    std::uintmax_t count = 0;
    std::uintmax_t fixed_bytes = 0;      // scalar properties, binary
    std::uintmax_t min_list_bytes = 0;   // list properties: count field plus three entries
    std::size_t properties = 0;
};

std::uintmax_t plyTypeSize(const std::string& type) {
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
    if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32") return 4;
    if (type == "double" || type == "float64") return 8;
    return 0;
}

// Every record against the header: OpenMesh's reader takes each list's count as it finds it, so
// a face whose count reads four billion would make it loop and allocate for that many. Lists
// must fit in their record, and a face's corners must be among the vertices.
Status checkPlyRecords(const std::filesystem::path& file, std::uintmax_t header_bytes, std::uintmax_t size,
                       const std::vector<PlyElement>& elements, const std::string& format) {
    std::uintmax_t vertices = 0;
    for (const PlyElement& element : elements)
        if (element.name == "vertex") vertices = element.count;
    auto isFaceCorners = [](const PlyElement& element, const PlyProperty& property) {
        return element.name == "face" && (property.name == "vertex_indices" || property.name == "vertex_index");
    };
    std::ifstream in(file, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(header_bytes));
    if (format == "ascii") {
        std::string line;
        std::uintmax_t line_number = 0;
        for (const PlyElement& element : elements) {
            for (std::uintmax_t r = 0; r < element.count;) {
                if (!std::getline(in, line)) return makeError("truncated: the PLY file ends inside its \"" + element.name + "\" elements");
                ++line_number;
                if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
                std::istringstream words(line);
                std::string word;
                for (const PlyProperty& property : element.layout) {
                    if (!(words >> word))
                        return makeError(element.name + " " + count(r) + " (line " + count(line_number) + " after the header) has too few values");
                    if (!property.count_size) {
                        if (!isFiniteNumber(word))
                            return makeError(element.name + " " + count(r) + " (line " + count(line_number) + " after the header) " +
                                             notAFiniteNumber(word));
                        continue;
                    }
                    if (word.empty() || word.size() > 18 || word.find_first_not_of("0123456789") != std::string::npos)
                        return makeError(element.name + " " + count(r) + ": the list \"" + property.name + "\" has the count \"" +
                                         word.substr(0, 24) + "\"");
                    const std::uintmax_t items = std::stoull(word);
                    for (std::uintmax_t k = 0; k < items; ++k) {
                        if (!(words >> word))
                            return makeError(element.name + " " + count(r) + ": the list \"" + property.name + "\" announces " +
                                             count(items) + " values but has " + count(k));
                        if (isFaceCorners(element, property) &&
                            (word.find_first_not_of("0123456789") != std::string::npos || word.size() > 18 || std::stoull(word) >= vertices))
                            return makeError(element.name + " " + count(r) + ": the corner \"" + word.substr(0, 24) +
                                             "\" is not one of the " + count(vertices) + " vertices");
                    }
                }
                // OpenMesh reads the values as a stream of words: one too many on a line shifts
                // every record after it.
                if (words >> word)
                    return makeError(element.name + " " + count(r) + " (line " + count(line_number) +
                                     " after the header) has more values than the header gives it");
                ++r;
            }
        }
        return Status::success();
    }
    // Binary: walk the records through a buffer, reading each list's count in the file's byte order.
    const bool big_endian = format == "binary_big_endian";
    std::vector<char> buffer(1 << 16);
    std::size_t filled = 0, at = 0;
    std::uintmax_t consumed = header_bytes;
    auto take = [&](std::uintmax_t bytes, char* out) {
        while (bytes > 0) {
            if (at == filled) {
                in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
                filled = static_cast<std::size_t>(in.gcount());
                at = 0;
                if (filled == 0) return false;
            }
            const std::size_t n = static_cast<std::size_t>(std::min<std::uintmax_t>(bytes, filled - at));
            if (out) {
                std::memcpy(out, buffer.data() + at, n);
                out += n;
            }
            at += n;
            bytes -= n;
            consumed += n;
        }
        return true;
    };
    auto readUnsigned = [&](std::uintmax_t bytes, std::uintmax_t& value) {
        unsigned char raw[8] = {};
        if (!take(bytes, reinterpret_cast<char*>(raw))) return false;
        value = 0;
        for (std::uintmax_t b = 0; b < bytes; ++b)
            value |= static_cast<std::uintmax_t>(raw[big_endian ? bytes - 1 - b : b]) << (8 * b);
        return true;
    };
    for (const PlyElement& element : elements) {
        for (std::uintmax_t r = 0; r < element.count; ++r) {
            for (const PlyProperty& property : element.layout) {
                if (!property.count_size) {
                    if (!take(property.size, nullptr))
                        return makeError("truncated: the PLY file ends inside " + element.name + " " + count(r));
                    continue;
                }
                std::uintmax_t items = 0;
                if (!readUnsigned(property.count_size, items))
                    return makeError("truncated: the PLY file ends inside " + element.name + " " + count(r));
                if (items > (size - consumed) / property.size)
                    return makeError(element.name + " " + count(r) + ": the list \"" + property.name + "\" announces " +
                                     count(items) + " values, more than the rest of the file holds");
                for (std::uintmax_t k = 0; k < items; ++k) {
                    std::uintmax_t index = 0;
                    if (!readUnsigned(property.size, index))
                        return makeError("truncated: the PLY file ends inside " + element.name + " " + count(r));
                    if (isFaceCorners(element, property) && property.size >= 4 && index >= vertices)
                        return makeError(element.name + " " + count(r) + ": the corner " + count(index) +
                                         " is not one of the " + count(vertices) + " vertices");
                }
            }
        }
    }
    return Status::success();
}

Result<FileFormat> checkPly(const std::filesystem::path& file, std::uintmax_t size) {
    const std::string head = readPrefix(file, 64 * 1024);
    if (head.compare(0, 3, "ply") != 0 || head.size() < 4 || (head[3] != '\n' && head[3] != '\r'))
        return makeError("not a PLY file: it does not start with \"ply\"");
    // A line of its own: OpenMesh's reader looks for exactly that line and reads on until it
    // finds one ("xend_header" is not one).
    std::size_t end = std::string::npos;
    for (std::size_t at = head.find("\nend_header"); at != std::string::npos; at = head.find("\nend_header", at + 1)) {
        const std::size_t after = at + 11;
        if (after == head.size() || head[after] == '\n' || (head[after] == '\r' && after + 1 < head.size() && head[after + 1] == '\n')) {
            end = at + 1;
            break;
        }
    }
    if (end == std::string::npos) return makeError("the PLY header has no end_header line (truncated or not a PLY file)");
    const auto body_start = head.find('\n', end);
    const std::uintmax_t header_bytes = body_start == std::string::npos ? head.size() : body_start + 1;
    std::istringstream lines(head.substr(0, end));
    std::string line, format;
    std::vector<PlyElement> elements;
    std::size_t header_line = 0;
    while (std::getline(lines, line)) {
        ++header_line;
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        // OpenMesh's reader crashes on some headers it does not understand (a property with no
        // element before it): anything but the PLY keywords is an error here.
        if (header_line == 1 || keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
        if (keyword != "format" && keyword != "element" && keyword != "property")
            return makeError("line " + std::to_string(header_line) + " of the PLY header is not a PLY keyword: \"" +
                             line.substr(0, 40) + "\"");
        if (keyword == "property" && elements.empty())
            return makeError("line " + std::to_string(header_line) + " of the PLY header is a property of no element");
        if (keyword == "format") {
            std::string version, extra;
            words >> format >> version;
            // OpenMesh's reader hung on a version it could not read ("1.0" is the only one).
            if (version != "1.0" || (words >> extra))
                return makeError("the PLY header's format line \"" + line.substr(0, 60) + "\" is not \"format TYPE 1.0\"");
        } else if (keyword == "element") {
            PlyElement element;
            std::string count_text;
            words >> element.name >> count_text;
            if (count_text.empty() || count_text.find_first_not_of("0123456789") != std::string::npos ||
                count_text.size() > 19)
                return makeError("the PLY header's element \"" + element.name + "\" has an invalid count \"" + count_text + "\"");
            element.count = std::stoull(count_text);
            elements.push_back(element);
        } else if (keyword == "property" && !elements.empty()) {
            std::string type;
            words >> type;
            PlyElement& element = elements.back();
            ++element.properties;
            PlyProperty property;
            if (type == "list") {
                std::string count_type, item_type;
                words >> count_type >> item_type >> property.name;
                property.count_size = plyTypeSize(count_type);
                property.size = plyTypeSize(item_type);
                if (!property.count_size || !property.size)
                    return makeError("the PLY header's list \"" + property.name + "\" has an unknown type");
                element.min_list_bytes += property.count_size + 3 * property.size;
            } else {
                words >> property.name;
                property.size = plyTypeSize(type);
                if (!property.size)
                    return makeError("the PLY header's property \"" + property.name + "\" has an unknown type \"" + type + "\"");
                element.fixed_bytes += property.size;
            }
            element.layout.push_back(property);
        }
    }
    const auto has = [&](const char* name) {
        return std::any_of(elements.begin(), elements.end(), [&](const PlyElement& e) { return e.name == name; });
    };
    if (!has("vertex")) return makeError("the PLY header has no vertex element");
    if (!has("face")) return makeError("the PLY file has no faces, only points (a point cloud?): Opal needs a surface");
    if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        return makeError("the PLY header has an unknown format \"" + format + "\"");
    const bool ascii = format == "ascii";
    const std::uintmax_t body = size > header_bytes ? size - header_bytes : 0;
    std::uintmax_t needed = 0;
    for (const PlyElement& element : elements) {
        // Records of no properties take no bytes, so no file size bounds their count, and
        // OpenMesh's reader loops once per record: "element x 9999999999999999999" hung it.
        if (element.count > 0 && element.properties == 0)
            return makeError("the PLY header's element \"" + element.name + "\" has no properties but announces " +
                             count(element.count) + " of them");
        // An ASCII record needs at least one digit and one separator per value.
        const std::uintmax_t per_record = ascii ? 2 * (element.properties + (element.min_list_bytes ? 3 : 0))
                                                : element.fixed_bytes + element.min_list_bytes;
        const std::uintmax_t available = body > needed ? body - needed : 0;
        if (element.count > 0 && per_record > 0 && element.count > available / per_record + 1)
            return makeError("the PLY header announces " + count(element.count) + " " + element.name +
                             " elements (at least " + count(element.count * per_record) + " bytes), but only " +
                             count(body) + " bytes follow the header (truncated?)");
        needed += element.count * per_record;
    }
    // The walk also finds a cut file: it ends inside an element.
    if (const Status walked = checkPlyRecords(file, header_bytes, size, elements, format); !walked)
        return makeError(walked.error());
    return FileFormat{ascii ? "PLY (ascii)" : "PLY (binary)", "ply"};
}

// The face records of an ASCII OFF file: each line "n i1 ... in" with n indices, each below the
// vertex count. OpenMesh's reader takes n as it finds it, so a line that is not a face (one more
// vertex than announced: "-66.07 173.9 157.9") would make it loop four billion times.
Status checkOffFaces(const std::filesystem::path& file, std::uintmax_t vertices, std::uintmax_t faces,
                     std::pair<std::size_t, std::size_t> vertex_words) {
    std::ifstream in(file, std::ios::binary);
    std::string line;
    // Data lines before the faces: the signature, the counts, the vertices.
    std::uintmax_t to_skip = 2 + vertices;
    std::uintmax_t line_number = 0, checked = 0;
    auto isDigits = [](const std::string& word) {
        return !word.empty() && word.size() <= 19 && word.find_first_not_of("0123456789") == std::string::npos;
    };
    while (checked < faces && std::getline(in, line)) {
        ++line_number;
        if (line.find('\0') != std::string::npos)
            return makeError("not an OFF file: line " + count(line_number) + " contains binary data");
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        if (to_skip > 0) {
            --to_skip;
            // A vertex line: OpenMesh reads its numbers as a stream of words, so a line with too
            // few or too many shifts every record after it.
            if (to_skip < vertices) {
                std::istringstream numbers(line);
                std::string number;
                std::size_t n = 0;
                while (numbers >> number) {
                    if (!isFiniteNumber(number))
                        return makeError("line " + count(line_number) + " should be a vertex, but " + notAFiniteNumber(number));
                    ++n;
                }
                if (n < vertex_words.first || n > vertex_words.second)
                    return makeError("line " + count(line_number) + " should be a vertex of " + std::to_string(vertex_words.first) +
                                     (vertex_words.second != vertex_words.first ? " to " + std::to_string(vertex_words.second) : "") +
                                     " numbers, but holds " + std::to_string(n));
            }
            continue;
        }
        std::istringstream words(line);
        std::string word;
        words >> word;
        if (!isDigits(word))
            return makeError("line " + count(line_number) + " should be a face (a vertex count, then the indices), but starts with \"" +
                             word.substr(0, 24) + "\"");
        const std::uintmax_t corners = std::stoull(word);
        for (std::uintmax_t k = 0; k < corners; ++k) {
            if (!(words >> word))
                return makeError("line " + count(line_number) + ": the face announces " + count(corners) +
                                 " corners but lists " + count(k));
            if (!isDigits(word) || std::stoull(word) >= vertices)
                return makeError("line " + count(line_number) + ": the face's corner \"" + word.substr(0, 24) +
                                 "\" is not one of the " + count(vertices) + " vertices");
        }
        // Nothing after the corners: OpenMesh's reader reads a stream of words, so a face colour
        // or a stray number shifted every face after it (a fuzzer finding: 6 GB asked for).
        if (words >> word)
            return makeError("line " + count(line_number) + ": the face has more numbers than its " + count(corners) +
                             " corners (face colours are not read)");
        if (corners < 3)
            return makeError("line " + count(line_number) + ": a face needs three corners, this one has " + count(corners));
        ++checked;
    }
    if (checked < faces)
        return makeError("truncated: the OFF header announces " + count(vertices) + " vertices and " + count(faces) +
                         " faces, one a line, but the file ends after " + count(checked) + " faces");
    return Status::success();
}

Result<FileFormat> checkOff(const std::filesystem::path& file, std::uintmax_t size) {
    const std::string head = readPrefix(file, 4096);
    std::istringstream words(head);
    std::string signature;
    words >> signature;
    if (signature.find("OFF") == std::string::npos) return makeError("not an OFF file: it does not start with \"OFF\"");
    // The signature is OFF with its optional prefixes, and nothing else (OpenMesh's reader hung
    // on "OFFA" followed by zero bytes).
    static const std::regex signatures(R"((ST)?C?N?4?n?OFF(BINARY)?)");
    if (!std::regex_match(signature, signatures) || !looksLikeText(head.substr(0, std::min<std::size_t>(head.size(), 256))))
        return makeError("not an OFF file: its first word \"" + signature.substr(0, 16) + "\" is not an OFF signature");
    // Binary OFF is rare, and its variants (counts in text or not, colours per face or not)
    // cannot be checked before OpenMesh's reader loops over what it finds.
    if (head.find("BINARY") != std::string::npos)
        return makeError("binary OFF files are not read: save the scan as ASCII OFF, PLY or STL");
    // Skip comment lines, then read the counts.
    std::uintmax_t vertices = 0, faces = 0;
    std::string line;
    std::getline(words, line);
    // The signature alone on its line, then the counts alone on theirs: OpenMesh's reader reads
    // the counts from the line after the signature whatever comes first, and hung on counts it
    // took from a vertex.
    if (line.find_first_not_of(" \t\r") != std::string::npos)
        return makeError("the OFF signature line holds more than the signature (put the counts on the next line)");
    auto isCount = [](const std::string& word) {
        return !word.empty() && word.size() <= 18 && word.find_first_not_of("0123456789") == std::string::npos;
    };
    bool found_counts = false;
    while (std::getline(words, line)) {
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        std::istringstream counts(line);
        std::string v, f, e, extra;
        counts >> v >> f >> e;
        if (!isCount(v) || !isCount(f) || (!e.empty() && !isCount(e)) || (counts >> extra))
            return makeError("the OFF header's counts line \"" + line.substr(0, 40) + "\" is not three counts");
        vertices = std::stoull(v);
        faces = std::stoull(f);
        found_counts = true;
        break;
    }
    if (!found_counts) return makeError("the OFF header has no vertex and face counts");
    const std::uintmax_t per_vertex = 6, per_face = 8;
    if (vertices > size / per_vertex || faces > size / per_face)
        return makeError("the OFF header announces " + count(vertices) + " vertices and " + count(faces) +
                         " faces, more than a file of " + count(size) + " bytes can hold (truncated?)");
    // The numbers a vertex line holds, from the signature's prefixes: [ST][C][N][4]OFF.
    const std::string prefix = signature.substr(0, signature.find("OFF"));
    std::pair<std::size_t, std::size_t> vertex_words{3, 3};
    if (prefix.find('4') != std::string::npos) vertex_words = {4, 4};
    if (prefix.find('N') != std::string::npos) vertex_words = {vertex_words.first + 3, vertex_words.second + 3};
    if (prefix.find('C') != std::string::npos) vertex_words = {vertex_words.first + 3, vertex_words.second + 4};
    if (prefix.find("ST") != std::string::npos) vertex_words = {vertex_words.first + 2, vertex_words.second + 2};
    const Status records = checkOffFaces(file, vertices, faces, vertex_words);
    if (!records) return makeError(records.error());
    return FileFormat{"OFF (ascii)", "off"};
}

// OBJ has no counts in a header; the reader's memory grows with what it reads. Every face line
// must name at least three of the vertices defined before it ("f 1 2 3", "f 1/1/1 ...", "f -3 -2
// -1"): OpenMesh's reader stops on an assertion at a face that names none.
Result<FileFormat> checkObj(const std::filesystem::path& file) {
    const std::string head = readPrefix(file, 4096);
    if (!looksLikeText(head)) return makeError("not an OBJ file: it contains binary data");
    std::ifstream in(file, std::ios::binary);
    std::string line;
    std::uintmax_t line_number = 0, vertices = 0;
    while (std::getline(in, line)) {
        ++line_number;
        if (line.find('\0') != std::string::npos)
            return makeError("not an OBJ file: line " + count(line_number) + " contains binary data");
        // Vertex data: "v x y z [w | r g b]", "vn x y z", "vt u v [w]", every word a finite number.
        if (const std::size_t key_end = line.find_first_of(" \t"); key_end != std::string::npos && line[0] == 'v') {
            const std::string key = line.substr(0, key_end);
            if (key == "v" || key == "vn" || key == "vt") {
                std::istringstream numbers(line.substr(key_end));
                std::string number;
                std::size_t n = 0;
                while (numbers >> number) {
                    if (!isFiniteNumber(number))
                        return makeError("line " + count(line_number) + ": the " + (key == "v" ? "vertex" : key == "vn" ? "normal" : "texture coordinate") +
                                         " " + notAFiniteNumber(number));
                    ++n;
                }
                const std::size_t least = key == "vt" ? 2 : 3, most = key == "v" ? 7 : 3;  // OpenMesh reads no 1D texture coordinate
                if (n < least || n > most)
                    return makeError("line " + count(line_number) + ": \"" + key + "\" needs " + std::to_string(least) +
                                     (most != least ? " to " + std::to_string(most) : "") + " numbers, this one has " + std::to_string(n));
                if (key == "v") ++vertices;
                continue;
            }
        }
        if (line.size() < 2 || (line[1] != ' ' && line[1] != '\t')) continue;
        if (line[0] != 'f') continue;
        std::istringstream words(line.substr(2));
        std::string corner;
        int corners = 0;
        while (words >> corner) {
            // The vertex index is what comes before the first '/'.
            const std::string index = corner.substr(0, corner.find('/'));
            const bool negative = !index.empty() && index[0] == '-';
            const std::string digits = negative ? index.substr(1) : index;
            if (digits.empty() || digits.size() > 18 || digits.find_first_not_of("0123456789") != std::string::npos ||
                std::stoull(digits) == 0 || std::stoull(digits) > vertices)
                return makeError("line " + count(line_number) + ": the face's corner \"" + corner.substr(0, 24) +
                                 "\" is not one of the " + count(vertices) + " vertices before it");
            ++corners;
        }
        if (corners < 3)
            return makeError("line " + count(line_number) + ": a face needs three corners, this one has " +
                             std::to_string(corners));
    }
    return FileFormat{"OBJ", "obj"};
}

}  // namespace

Result<FileFormat> checkHeader(const std::filesystem::path& file, std::uintmax_t size) {
    const std::string extension = lowerExtension(file);
    if (extension == "stl") return checkStl(file, size);
    if (extension == "ply") return checkPly(file, size);
    if (extension == "off") return checkOff(file, size);
    if (extension == "obj") return checkObj(file);
    return makeError("unknown scan format '." + extension + "'");
}

}  // namespace opal::importer
