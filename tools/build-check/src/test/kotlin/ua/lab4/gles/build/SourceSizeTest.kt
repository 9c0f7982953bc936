package ua.lab4.gles.build

import java.io.File
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test

/**
 * Small files and short functions (issue 34): every Kotlin file of a module's main sources (src/main and the app's
 * src/screens) has at most [MAX_FILE] lines and every function at most [MAX_FUN], counted from its `fun` line to
 * its closing brace (an expression body: to the line before the next blank line or declaration). Braces in string
 * and character literals and after `//` are not counted. Fails naming each file and function over.
 */
class SourceSizeTest {
    private val files = BuildFiles()

    @Test
    fun `every main file and function is small`() {
        val sources = files.modules.flatMap { m ->
            listOf("src/main", "src/screens").map { File(files.root, "$m/$it") }
        }.filter { it.isDirectory }.flatMap { dir -> dir.walk().filter { it.extension == "kt" }.toList() }
        assertTrue(sources.size > 100, "the main sources were not found under ${files.root}: $sources")
        val over = sources.sorted().flatMap { f -> overs(f.relativeTo(files.root).path, f.readLines()) }
        assertEquals(emptyList<String>(), over, "split these (files <= $MAX_FILE lines, functions <= $MAX_FUN)")
    }

    @Test
    fun `a long file and a long function, block or expression body, are found`() {
        val body = List(MAX_FUN) { "    val x$it = \"{\" // }" }
        val block = listOf("fun long() {") + body + "}"
        val expression = listOf("fun long(): Int =") + List(MAX_FUN) { "    1 +" } + "    1"
        assertEquals(listOf("f.kt:1 long (62 lines)"), overs("f.kt", block))
        assertEquals(listOf("f.kt:1 long (62 lines)"), overs("f.kt", expression))
        assertEquals(emptyList<String>(), overs("f.kt", listOf("fun short() {") + body.drop(2) + "}"))
        assertEquals(listOf("f.kt: ${MAX_FILE + 1} lines"), overs("f.kt", List(MAX_FILE + 1) { "" }))
    }

    /** What of [lines] (a file at [path]) is over: the file's length, each function's. */
    private fun overs(path: String, lines: List<String>): List<String> {
        val found = mutableListOf<String>()
        if (lines.size > MAX_FILE) found += "$path: ${lines.size} lines"
        for ((i, line) in lines.withIndex()) {
            val name = FUN.find(line)?.groupValues?.get(1) ?: continue
            val length = functionEnd(lines, i) - i + 1
            if (length > MAX_FUN) found += "$path:${i + 1} $name ($length lines)"
        }
        return found
    }

    /** The index of the last line of the function declared on line [start]. */
    private fun functionEnd(lines: List<String>, start: Int): Int {
        var depth = 0
        var opened = false
        for (j in start until lines.size) {
            if (j > start && !opened && (lines[j].isBlank() || DECLARATION.containsMatchIn(lines[j]))) return j - 1
            for (c in code(lines[j])) {
                if (c == '{') {
                    depth++
                    opened = true
                } else if (c == '}') {
                    depth--
                }
            }
            if (opened && depth <= 0) return j
        }
        return lines.size - 1
    }

    /** [line] without its string and character literals and its `//` comment. */
    private fun code(line: String): String =
        line.replace(Regex("\"(\\\\.|[^\"\\\\])*\""), "\"\"").replace(Regex("'(\\\\.|[^'\\\\])'"), "''")
            .substringBefore("//")

    private companion object {
        const val MAX_FILE = 220
        const val MAX_FUN = 60
        const val MODIFIERS = "(?:(?:public|private|internal|protected|override|inline|operator|infix|open)\\s+)*"

        /** A function's declaration; group 1 its name (after a receiver type, if any). */
        val FUN = Regex("^\\s*${MODIFIERS}fun\\s+(?:<[^>]*>\\s*)?(?:[\\w.]+\\.)?(\\w+)\\s*\\(")

        /** The start of the next declaration, which ends an expression body. */
        val DECLARATION = Regex("^\\s*$MODIFIERS(?:fun|val|var|class|object)\\s")
    }
}
