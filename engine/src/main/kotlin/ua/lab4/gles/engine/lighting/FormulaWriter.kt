package ua.lab4.gles.engine.lighting

/**
 * The pieces an option's part of the formula ([ModelOption.notes]) is written with, so that it is written once and
 * both renderings follow: [FormulaText] writes them as the hint's plain text, the report's FormulaOmml as a Word
 * equation. Each function returns the written piece; pieces are joined by plain concatenation.
 */
public interface FormulaWriter {
    /** A name, a number or an operator (upright in an equation). */
    public fun upright(text: String): String

    /** A letter (italic in an equation). */
    public fun italic(text: String): String

    /** [base] with the subscript [index] (as text: digits become ₀..₉, other indices follow the base). */
    public fun sub(base: String, index: String): String

    /** [numerator] over [denominator] (as text: `(numerator)/denominator`). */
    public fun fraction(numerator: String, denominator: String): String

    /** [inner] between [open] and [close]. */
    public fun delimited(inner: String, open: String = "(", close: String = ")"): String

    /** `=` (as text with a space each side). */
    public val equals: String

    /** `+` (as text with a space each side). */
    public val plus: String

    /** A written product dot: `·` (N·H). */
    public val dot: String

    /** A product the equation writes by juxtaposition and the text with `·` (w₁·Cres). */
    public val times: String

    /** Between two statements of one line: `, ` (an equation: a comma and a quad). */
    public val comma: String
}
