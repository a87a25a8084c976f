#pragma once
// Shared plumbing of torsionbench-cli sub-commands: registration, argument helpers, output.

#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace torsion::core {
struct CrankshaftModel;
}

namespace torsion::cli {

/// Bad command-line usage (unknown option, malformed list ...). Exit code 2, message on stderr.
class UsageError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

/// A sub-command: receives its own arguments (without program and command name), writes its
/// output to stdout and returns the exit code. Throwing UsageError, torsion::core::InputError or
/// ComputationError makes main print the message to stderr and exit with 2.
using CommandFunction = std::function<int(const QStringList &args)>;

/// Whether a command needs a QCoreApplication (its own path, QProcess). The others run on
/// QtCore's types alone: constructing the application is left out of their start-up.
enum class NeedsApplication { No, Yes };

struct Command
{
    QString name;
    QString synopsis; ///< one line for --help, e.g. "orders RUN [--orders LIST] [--json]"
    CommandFunction run;
    NeedsApplication application = NeedsApplication::No;
};

/// All registered commands in name order.
[[nodiscard]] const std::vector<Command> &commands();

/// Registers a command at static-initialisation time (use TORSION_CLI_COMMAND in a .cpp of the
/// torsionbench-cli executable itself, not of a library, so the linker keeps it).
struct CommandRegistrar
{
    CommandRegistrar(QString name, QString synopsis, CommandFunction run,
                     NeedsApplication application = NeedsApplication::No);
};

#define TORSION_CLI_CONCAT2(a, b) a##b
#define TORSION_CLI_CONCAT(a, b) TORSION_CLI_CONCAT2(a, b)
#define TORSION_CLI_COMMAND(name, synopsis, ...)                                                   \
    static const ::torsion::cli::CommandRegistrar TORSION_CLI_CONCAT(tbCliRegistrar_, __LINE__)(   \
        QStringLiteral(name), QStringLiteral(synopsis), __VA_ARGS__)

/// Simple option parser for "--flag", "--key VALUE" and positionals.
class Arguments
{
public:
    /// `valueOptions` take a value ("--orders"), `flags` do not ("--json"). Unknown options throw.
    Arguments(const QStringList &args, const QStringList &valueOptions, const QStringList &flags);

    [[nodiscard]] bool flag(const QString &name) const { return m_flags.contains(name); }
    [[nodiscard]] bool has(const QString &name) const;
    [[nodiscard]] QString value(const QString &name, const QString &fallback = {}) const;
    /// Every value of a repeatable option, in command-line order.
    [[nodiscard]] QStringList values(const QString &name) const;
    [[nodiscard]] const QStringList &positionals() const { return m_positionals; }
    /// The i-th positional argument or UsageError naming `what` when it is missing.
    [[nodiscard]] QString positional(int i, const char *what) const;
    /// Rejects more positionals than `count`.
    void expectPositionals(int count) const;

private:
    QStringList m_flags;
    QList<QPair<QString, QString>> m_values;
    QStringList m_positionals;
};

/// The value of `option` as an integer in [1, 1e9], `fallback` when absent; UsageError otherwise.
[[nodiscard]] int positiveInteger(const Arguments &a, const QString &option, int fallback);

/// One finite number; throws UsageError naming `option` for anything else.
[[nodiscard]] double parseNumber(const QString &text, const QString &option);

/// "3,4.5,6" -> {3, 4.5, 6}; throws UsageError naming `option` for anything else.
[[nodiscard]] std::vector<double> parseNumberList(const QString &text, const QString &option);

/// "F0:F1:STEP" -> F0, F0+STEP, ... <= F1 (inclusive within STEP/1e6); throws UsageError.
[[nodiscard]] std::vector<double> parseRange(const QString &text, const QString &option);

/// Writes an indented JSON document plus newline to stdout.
void printJson(const QJsonObject &object);

/// Plain-text table with right-aligned numeric columns, for the default human-readable output.
class TextTable
{
public:
    explicit TextTable(QStringList headers);
    void addRow(QStringList cells);
    /// Writes the table to stdout.
    void print() const;

private:
    QStringList m_headers;
    QList<QStringList> m_rows;
};

/// Formats a number for tables: `digits` significant digits, 'g' format.
[[nodiscard]] QString num(double value, int digits = 6);

/// The directory a model's relative paths resolve against ("" for the built-in "default").
[[nodiscard]] QString modelDir(const QString &model);

/// Station index by name; "ring" / "damper ring" is the ring DOF (index = stations) when
/// `allowRing`. UsageError naming `option` and listing the stations otherwise.
[[nodiscard]] int dofIndex(const core::CrankshaftModel &m, const QString &name, const char *option,
                           bool allowRing);

} // namespace torsion::cli
