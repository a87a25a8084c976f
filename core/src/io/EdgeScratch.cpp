#include "io/EdgeScratch.h"

#include <QDir>
#include <QFile>

#include <sys/statvfs.h>

#include <bit>
#include <stdexcept>
#include <string>

namespace torsion::core::detail {

namespace {

constexpr std::uint32_t kEscape = 0xFFFFFFFFu;
constexpr std::size_t kHeaderWords = 3;

} // namespace

void encodeEdges(std::span<const double> edges, std::vector<std::uint32_t> &out)
{
    std::uint64_t last = 0, step = 0;
    for (const double t : edges) {
        const auto bits = std::bit_cast<std::uint64_t>(t);
        const std::uint64_t d = bits - last;
        const std::uint64_t dd = d - step;
        const std::uint64_t z = (dd << 1) ^ (0 - (dd >> 63));
        if (z < kEscape) {
            out.push_back(static_cast<std::uint32_t>(z));
        } else {
            out.push_back(kEscape);
            out.push_back(static_cast<std::uint32_t>(z));
            out.push_back(static_cast<std::uint32_t>(z >> 32));
        }
        last = bits;
        step = d;
    }
}

bool decodeEdges(std::span<const std::uint32_t> payload, std::size_t count,
                 std::vector<double> &out)
{
    if (count > payload.size()) // an edge takes a word at least
        return false;
    out.resize(count);
    std::uint64_t last = 0, step = 0;
    std::size_t w = 0;
    const std::size_t words = payload.size();
    for (std::size_t i = 0; i < count; ++i) {
        if (w >= words)
            return false;
        std::uint64_t z = payload[w++];
        if (z == kEscape) {
            if (words - w < 2)
                return false;
            z = payload[w] | (std::uint64_t(payload[w + 1]) << 32);
            w += 2;
        }
        step += (z >> 1) ^ (0 - (z & 1));
        last += step;
        out[i] = std::bit_cast<double>(last);
    }
    return w == words;
}

EdgeScratch::EdgeScratch(std::uint32_t channels, std::uint64_t expectedEdges) : m_channels(channels)
{
    // tempPath() is empty when $TMPDIR names no directory: no copy then, rather than one in the
    // working directory.
    const QString dir = QDir::tempPath();
    if (dir.isEmpty())
        return;
    // A word an edge; at least as much left free as the copy takes. statvfs(), not
    // QStorageInfo, which finds no volume in a chroot (it looks the path up in the mount table);
    // where the free space cannot be told the copy is tried, and a full disk makes it unusable.
    struct statvfs disk; // filled by statvfs() when it returns 0
    const double need = 2.0 * 4.0 * static_cast<double>(expectedEdges);
    if (::statvfs(QFile::encodeName(dir).constData(), &disk) == 0 &&
        static_cast<double>(disk.f_bavail) * static_cast<double>(disk.f_frsize) < need)
        return;
    m_file.setFileTemplate(QDir(dir).filePath(QStringLiteral("torsionbench-edges-XXXXXX")));
    m_usable = m_file.open();
}

void EdgeScratch::append(std::uint32_t channel, std::span<const double> edges) noexcept
{
    if (!m_usable || edges.empty())
        return;
    if (channel >= m_channels || edges.size() > 0xFFFFFFFFu) {
        m_usable = false;
        return;
    }
    try {
        m_words.assign(kHeaderWords, 0);
        encodeEdges(edges, m_words);
        m_words[0] = channel;
        m_words[1] = static_cast<std::uint32_t>(edges.size());
        m_words[2] = static_cast<std::uint32_t>(m_words.size() - kHeaderWords);
        const auto size = static_cast<qint64>(m_words.size() * sizeof(std::uint32_t));
        m_usable = m_file.write(reinterpret_cast<const char *>(m_words.data()), size) == size;
        if (m_usable)
            m_bytes += static_cast<std::uint64_t>(size);
    } catch (...) {
        m_usable = false; // out of memory for the encoding: the text is read again
    }
}

bool EdgeScratch::finish() noexcept
{
    m_usable = m_usable && m_file.flush();
    if (m_usable)
        rewind();
    return m_usable;
}

void EdgeScratch::rewind()
{
    m_usable = m_usable && m_file.seek(0);
    m_reading = m_usable;
}

void EdgeScratch::fail(const char *what) const
{
    throw std::runtime_error("reading back the scratch copy of the edges '" +
                             m_file.fileName().toStdString() + "': " + what);
}

bool EdgeScratch::next(std::uint32_t &channel, std::vector<double> &edges)
{
    if (!m_reading)
        fail("it is not written out");
    std::uint32_t header[kHeaderWords];
    const qint64 got = m_file.read(reinterpret_cast<char *>(header), sizeof header);
    if (got == 0 && m_file.atEnd()) {
        rewind();
        return false;
    }
    if (got != static_cast<qint64>(sizeof header))
        fail("a piece's header is cut short");
    if (header[0] >= m_channels)
        fail("a piece names a channel the copy was not made for");
    m_words.resize(header[2]);
    const auto size = static_cast<qint64>(m_words.size() * sizeof(std::uint32_t));
    if (m_file.read(reinterpret_cast<char *>(m_words.data()), size) != size)
        fail("a piece is cut short");
    if (!decodeEdges(m_words, header[1], edges))
        fail("a piece does not hold the edges it announces");
    channel = header[0];
    return true;
}

} // namespace torsion::core::detail
