package ua.lab4.gles.engine.testing

import java.io.File

/**
 * A module's packages as a one-way stack: each package directly under [base] has a [rank], and its files may refer
 * only to packages of a LOWER rank, never to one beside or above it, so no two packages import each other. The root
 * package is `""`: it may hold code only when [rank] gives it a place. Read from the source text (imports and fully
 * qualified references: `base.<package>.` names a package, `base.<Type>` the root package), so it needs no
 * compiler. Used by the package-stack tests of the engine, the app and the desktop.
 */
public class PackageStack(private val base: String, private val rank: Map<String, Int>) {
    private val reference = Regex(Regex.escape("$base.") + """(?:([a-z]+)\.|[A-Z])""")

    /**
     * Everything wrong with [module]'s main sources: packages the stack does not name or names but that do not
     * exist, files in an unranked package, and each reference sideways or up ("Mesh.kt (gl) uses render"). Empty
     * when the stack holds. [module] is found from the module's folder (Maven, Gradle) or the repository root.
     */
    public fun problems(module: String): List<String> = problems(sourceRoot(module))

    /** [problems] for the sources under [root], the folder of package [base]. */
    public fun problems(root: File): List<String> {
        val problems = mutableListOf<String>()
        val packages = root.listFiles().orEmpty().filter { it.isDirectory }.map { it.name }.toSet()
        val named = rank.keys - ""
        for (p in (packages - named).sorted()) problems += "package $p has no place in the stack"
        for (p in (named - packages).sorted()) problems += "the stack names $p, which does not exist"
        root.walk().filter { it.isFile && it.extension == "kt" }.sortedBy { it.path }.forEach { file ->
            val pkg = file.parentFile.relativeTo(root).path.substringBefore(File.separatorChar)
            val own = rank[pkg]
            if (own == null) {
                problems += "${file.name} is in ${label(pkg)}, which has no place in the stack"
                return@forEach
            }
            val used = reference.findAll(file.readText()).map { it.groupValues[1] }.toSet() - pkg
            for (other in used.sorted()) {
                if ((rank[other] ?: Int.MAX_VALUE) >=
                    own
                ) {
                    problems += "${file.name} (${label(pkg)}) uses ${label(other)}"
                }
            }
        }
        return problems
    }

    private fun label(pkg: String) = pkg.ifEmpty { "the root package" }

    private fun sourceRoot(module: String): File {
        val path = "src/main/kotlin/" + base.replace('.', '/')
        return listOf(File(path), File("$module/$path")).firstOrNull { it.isDirectory }
            ?: error("no $path here or in $module/ (the tests run in the module's or the repository's folder)")
    }
}
