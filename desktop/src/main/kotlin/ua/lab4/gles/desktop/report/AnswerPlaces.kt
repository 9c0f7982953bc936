package ua.lab4.gles.desktop.report

import java.io.File
import ua.lab4.gles.engine.lighting.PhongTerms

/**
 * Where the report shows the control questions' answers, as the words that point there in the report's language:
 * a formula «(N)» ([formula]), a figure «рисунок N» ([fig]), and code lines «лістинг N, lighting.glsl, рядки 12, 14»
 * ([at]), found by their text in the sources under [root] so they stay true when the code moves (a line no longer
 * there is an error naming it). The places the questions use are read once, here; a missing formula or figure is «».
 */
class AnswerPlaces(
    private val root: File,
    private val texts: ReportTexts,
    private val numbers: ReportNumbers,
    probe: PhongTerms?
) {
    val uk = texts.language == ReportLanguage.UK

    /** The listing (when it is in the report), the file's name and the numbers of its first lines holding [needles]. */
    fun at(path: String, vararg needles: String): String {
        val lines = File(root, path).readLines()
        val found = needles.map { n ->
            val index = lines.indexOfFirst { it.contains(n) }
            check(index >= 0) { "$path has no line with \"$n\": the control questions point at code that moved" }
            index + 1
        }
        val listing = numbers.listings[path]?.let { "${texts.listing.lowercase()} $it, " } ?: ""
        val file = path.substringAfterLast('/')
        val word = when {
            found.size == 1 -> if (uk) ", рядок " else ", line "
            else -> if (uk) ", рядки " else ", lines "
        }
        return "$listing$file$word${found.joinToString(", ")}"
    }

    /** «рисунок N» for the figure [key] ([ReportNumbers.figures]), «» when the report has none. */
    fun fig(key: String) = numbers.figures[key]?.let { (if (uk) "рисунок " else "figure ") + it } ?: ""

    /** «(N)» for the formula [key] ([ReportNumbers.formulas]), «» when the report has none. */
    fun formula(key: String) = numbers.formulas[key]?.let { "($it)" } ?: ""

    /** « (у точці зонда N·L = 0,981, α = 12,3°)» from the probe figure's numbers; «» without a probe. */
    val probed = probe?.let {
        val l = texts.language
        (if (uk) " (у точці зонда N·L = " else " (at the probe N·L = ") +
            "${l.number(it.cosTheta, 3)}, α = ${l.number(it.alphaDegrees, 1)}°)"
    } ?: ""

    private val phong = SourceSelection.LIGHTING_GLSL
    val general = formula("general")
    val diffuseFormula = formula("DIFFUSE")
    val specularFormula = formula("SPECULAR")
    val threeTerms = at(phong, "uKa * ", "cosTheta = max", "pow(cosAlpha")
    val lambert = at(phong, "cosTheta = max")
    val highlight = at(phong, "pow(cosAlpha")
    val cosine = at(phong, "norm = normalize(", "cosTheta = max")
    val reflected = at(phong, "reflect(")
    val normal = at(SourceSelection.MESH_BUILDER, "fun triangleNormal")
    val terms = fig("terms")
    val workbench = fig("workbench")
}
